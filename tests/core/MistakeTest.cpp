// The mistakes of --mistake and `lightlab check` as the state and matrices they draw with
// (core/Mistake.h), and the field of view's zoom, without GL.
#include "core/Check.h"
#include "core/Mistake.h"
#include "core/Parameters.h"
#include "core/Presentation.h"
#include "core/SceneState.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace lightlab::core;

namespace {

SceneState turned(Mistake m) {
    SceneState s;
    s.rotateX = 20.0f;
    s.rotateY = 30.0f;
    s.mistake = m;
    return s;
}

bool near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-6f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(a[c][r] - b[c][r]) > eps) return false;
    return true;
}

}  // namespace

TEST(Mistake, NamesRoundTripAndEveryMistakeSaysWhatWhereAndWhatToChange) {
    for (int i = 0; i < MISTAKES; ++i) {
        const Mistake m = Mistake(i);
        EXPECT_EQ(parseMistake(mistakeName(m)), m);
        if (m == Mistake::None) continue;
        const MistakeText& t = mistakeText(m);
        EXPECT_GT(t.what.size(), 20u) << mistakeName(m);
        EXPECT_TRUE(t.sheet.starts_with("sheet ") || t.sheet.starts_with("LIGHTING.md") || t.sheet.starts_with("MATERIALS.md") || t.sheet.starts_with("the conventions"))
            << mistakeName(m);
        EXPECT_GT(t.fix.size(), 10u) << mistakeName(m);
    }
    EXPECT_FALSE(parseMistake("normals"));
    // A parameter of the table: the command line, scene files and the page take it.
    const Parameter* p = findParameter("mistake");
    ASSERT_TRUE(p);
    SceneState s;
    p->set(s, parseParameter(*p, "eye-space"));
    EXPECT_EQ(s.mistake, Mistake::EyeSpace);
    EXPECT_THROW(parseParameter(*p, "eyespace"), ParameterError);
}

TEST(Mistake, NoneDrawsTheConventionsMatrices) {
    const SceneState s = turned(Mistake::None);
    const MistakenView v = mistakenView(s);
    EXPECT_TRUE(near(v.model, modelMatrix(s)));
    EXPECT_TRUE(near(v.lightingModel, modelMatrix(s)));
    EXPECT_EQ(v.normalMatrix, normalMatrix(modelMatrix(s)));
    EXPECT_EQ(v.eye, s.eye);
    EXPECT_FALSE(v.lightSign || v.noRenormalize || v.reflectSign || v.backSpecular);
    EXPECT_EQ(mistakenState(s), s);
}

TEST(Mistake, EachChangesWhatItSaysAndNothingElse) {
    const SceneState base = turned(Mistake::None);
    const glm::mat4 model = modelMatrix(base);
    EXPECT_EQ(mistakenView(turned(Mistake::NormalMatrix)).normalMatrix, glm::mat3(1.0f));
    EXPECT_EQ(mistakenView(turned(Mistake::InwardNormals)).normalMatrix, -normalMatrix(model));
    const MistakenView eye = mistakenView(turned(Mistake::EyeSpace));
    EXPECT_TRUE(near(eye.lightingModel, viewMatrix(base.eye) * model));
    EXPECT_EQ(eye.eye, glm::vec3(0.0f));
    EXPECT_TRUE(near(eye.model, model)) << "the object stays where it is on the screen";
    EXPECT_EQ(mistakenView(turned(Mistake::EyeOrigin)).eye, glm::vec3(0.0f));
    EXPECT_TRUE(mistakenView(turned(Mistake::LightSign)).lightSign);
    EXPECT_TRUE(mistakenView(turned(Mistake::NoRenormalize)).noRenormalize);
    EXPECT_TRUE(mistakenView(turned(Mistake::ReflectSign)).reflectSign);
    EXPECT_TRUE(mistakenView(turned(Mistake::BackSpecular)).backSpecular);
    // The rotations: degrees taken as radians, and Y before X.
    const glm::mat4 rx = glm::rotate(glm::mat4(1.0f), 20.0f, glm::vec3(1, 0, 0));
    EXPECT_TRUE(near(mistakenView(turned(Mistake::Radians)).model, glm::rotate(rx, 30.0f, glm::vec3(0, 1, 0))));
    const glm::mat4 ry = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 1, 0));
    EXPECT_TRUE(near(mistakenView(turned(Mistake::RotationOrder)).model,
                     glm::rotate(ry, glm::radians(20.0f), glm::vec3(1, 0, 0)), 1e-5f));
    const auto [x, y] = radiansTwice(base);
    EXPECT_NEAR(x, 20.0 * M_PI / 180.0, 1e-6);
    EXPECT_NEAR(y, 30.0 * M_PI / 180.0, 1e-6);
    // The state's parts: toggles.
    EXPECT_TRUE(mistakenState(turned(Mistake::AbsMax)).twoSided);
    SceneState twoSided = turned(Mistake::AbsMax);
    twoSided.twoSided = true;
    EXPECT_FALSE(mistakenState(twoSided).twoSided);
    EXPECT_EQ(mistakenState(turned(Mistake::Gamma)).gamma, MISTAKEN_GAMMA);
    SceneState gamma = turned(Mistake::Gamma);
    gamma.gamma = 1.8f;
    EXPECT_EQ(mistakenState(gamma).gamma, 1.0f);
    EXPECT_EQ(mistakenState(turned(Mistake::NoAmbient)).terms, (Terms{false, true, true}));
    EXPECT_EQ(mistakenState(turned(Mistake::AmbientOnly)).terms, (Terms{true, false, false}));
    // Every other part of the state is kept, the mistake itself included.
    SceneState back = mistakenState(turned(Mistake::NoAmbient));
    back.terms = base.terms;
    EXPECT_EQ(back, turned(Mistake::NoAmbient));
}

TEST(Check, FieldOfViewAndZoom) {
    EXPECT_EQ(zoomForFovy(45.0), 1.0f) << "exactly: lightlab's own pictures";
    EXPECT_EQ(fovyOfZoom(1.0f), 45.0);
    for (double f : {30.0, 36.87, 60.0, 72.3, 90.0}) EXPECT_NEAR(fovyOfZoom(zoomForFovy(f)), f, 1e-4);
    EXPECT_LT(zoomForFovy(90.0), 1.0f);
    EXPECT_GT(zoomForFovy(30.0), 1.0f);
}

TEST(Check, APictureWithoutABackgroundIsNotOfTheSceneAndNothingIsDrawn) {
    // A picture no colour fills: no render is asked for.
    Image noise(64, 48);
    unsigned seed = 1;
    for (auto& b : noise.pixels) b = std::uint8_t((seed = seed * 1103515245u + 12345u) >> 24);
    int renders = 0;
    const Image none;
    const CheckResult r = checkPicture(noise, SceneState{}, [&](const SceneState&) -> const Image& {
        ++renders;
        return none;
    });
    EXPECT_EQ(r.verdict, Verdict::NotTheScene);
    EXPECT_NE(r.reason.find("no plain background shows around a drawing"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("give a screenshot of your program's window"), std::string::npos) << r.reason;
    EXPECT_EQ(renders, 0);
    EXPECT_EQ(r.found.pictureWidth, 64);
}

TEST(Mistake, ThePanelsEquationsSayAMistakeIsDrawn) {
    SceneState s;
    EXPECT_EQ(equationText(s).find("mistake"), std::string::npos);
    s.mistake = Mistake::LightSign;
    EXPECT_NE(equationText(s).find("drawn with the mistake light-sign (not the equations above): the light's direction"),
              std::string::npos)
        << equationText(s);
}
