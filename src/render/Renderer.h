#pragma once
// Draws a SceneState into the bound framebuffer: the object through the lighting shader (the
// whole model of LIGHTING.md: up to 8 lights, specular, terms, gamma, per fragment or per vertex),
// the axes unlit, on the state's background colour, seen from its eye. Needs a current OpenGL 3.3
// core context for its whole life. Per frame it sets uniforms and draws; it allocates nothing,
// looks no uniform up, uploads a mesh only when the mesh's parameters changed and builds a
// program only the first time a program key (see programKey()) is drawn, or when the pisanka's
// pattern changed.
#include "core/FrameView.h"
#include "core/Image.h"
#include "core/SceneState.h"
#include "render/Framebuffer.h"
#include "render/GpuMesh.h"
#include "render/MapTexture.h"
#include "render/ShaderProgram.h"

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lightlab::render {

class Renderer {
public:
    Renderer();
    // framebuffer size in pixels (the window's framebuffer, not its size in screen units). Into a
    // multisampled framebuffer it clears and draws only the rectangle the scene (and the world
    // points `alsoDrawn`, lines to be drawn over it before the resolve) covers on the screen:
    // drawnRegion() gives it to Framebuffer::resolve.
    void render(const core::SceneState& state, int framebufferWidth, int framebufferHeight,
                std::span<const glm::vec3> alsoDrawn = {});
    // Where the last render() into a multisampled framebuffer drew (nothing after one into a
    // plain one: the whole picture is drawn).
    const std::optional<DrawnRegion>& drawnRegion() const { return mDrawnRegion; }
    // An image copied pixel for pixel into the bound framebuffer (`height` rows high), its
    // top-left corner at column x0, row `top` from the top: the labels of a comparison, the
    // window's labels of the vectors.
    void drawImage(const core::Image& image, int framebufferHeight, int x0 = 0, int top = 0);
    // Lines (a core::Mesh of Primitive::Lines, uploaded by the caller) over what is drawn, in
    // world space, seen as `state` sees, with no depth test: the window's probe and gizmos, and a
    // figure's (wider than a pixel, outlined in black); into the columns from x0 on, where the
    // picture is one half of a comparison.
    void drawOverlay(const GpuMesh& lines, const core::SceneState& state, int framebufferWidth, int framebufferHeight,
                     float lineWidth = 1.0f, int x0 = 0);

    // "GL_RENDERER / GL_VERSION" of the current context.
    static std::string contextDescription();

private:
    // The lit programs: one per key, with or without an ornament. A key is what only a program
    // can leave out on llvmpipe, which runs both sides of a branch (see lighting.glsl): bit 0
    // gamma != 1, bit 1 vertex shading, bit 2 specular light, bit 3 Blinn-Phong (with specular
    // light), bit 4 two-sided, bit 5 the sheet's one light, bit 6 a pisanka's smooth ornament edges; bits 7
    // to 10 the mistakes' arithmetic; bit 11 MATERIALS.md's colours, 12 to 14 its diffuse, specular and emission maps, 15
    // and 16 the maps' mistakes flipped-v and unlit-texture, 17 and 18 k_a and k_d taken from C_m;
    // then four bits the number of lights and two bits a
    // light, its kind (the lights' layout, written into the program).
    using ProgramKey = std::uint64_t;
    static ProgramKey programKey(const core::SceneState& state, const core::MistakenView& mistaken);
    struct OrnamentProgram {
        std::optional<ShaderProgram> program;  // ORNAMENT defined, the pattern's colours as constants
        std::optional<core::Ornament> ornament;  // the one `program` draws
        double length = 0.0;
    };

    void prepareObject(const core::SceneState& state);
    // The rectangle of the screen that the object (its bounds), the axes, the normals' lines
    // and `alsoDrawn` may cover, with a margin; the whole screen where one lies behind the eye.
    DrawnRegion screenRegion(const core::SceneState& state, const core::FrameView& frame, int width, int height,
                             std::span<const glm::vec3> alsoDrawn) const;
    // The plain lit program of a key, built the first time it is drawn.
    const ShaderProgram& litProgram(ProgramKey key);
    // The lit program of this ornament and key, built when the ornament (or the egg's length)
    // changes.
    const ShaderProgram& ornamentProgram(ProgramKey key, const core::Ornament& ornament, double length);
    // Every uniform of a lit program from the state, `eye` in the space the lighting is done in
    // (core::MistakenView's).
    static void setLighting(const ShaderProgram& program, const core::SceneState& state, glm::vec3 eye);

    std::map<ProgramKey, ShaderProgram> mLit;  // looked up per frame: no allocation
    std::map<ProgramKey, OrnamentProgram> mLitOrnament;
    ShaderProgram mUnlit;
    // Lines `lineWidth` pixels wide through the unlit program (bound, its colorScale and
    // modelViewMatrix set): core profile lines are one pixel wide, so a wider line is the line
    // drawn again at every whole-pixel offset within `radius` (half its width less half a pixel),
    // but those within `skipWithin` where that is not negative.
    void wideLines(const GpuMesh& lines, const glm::mat4& projection, int width, int height, float radius,
                   float skipWithin = -1.0f);

    GpuMesh mAxes, mAxesOnLight;  // in their colours; darker, on a light background
    std::optional<GpuMesh> mObject;
    MapTexture mMaps[3];  // MATERIALS.md's diffuse, specular and emission maps, on texture units 0, 1, 2
    std::optional<GpuMesh> mNormals;  // --show-normals: the object's normals as lines, made when first shown
    core::MeshParams mObjectParams;
    glm::vec3 mObjectMin{0.0f}, mObjectMax{0.0f};  // the object's bounds in object space
    std::optional<DrawnRegion> mDrawnRegion;
    // drawImage's images, each in a texture read through a framebuffer of its own, kept for the
    // next frames: a texture uploaded again while an earlier blit from it is still being drawn
    // makes llvmpipe wait for that blit (the window's labels are the same few images every frame).
    struct UploadedImage {
        Texture texture;
        FramebufferObject framebuffer;
        core::Image image;
        std::uint64_t used = 0;  // the drawImage call that last used it
    };
    static constexpr std::size_t KEPT_IMAGES = 16;
    std::vector<UploadedImage> mImages;
    std::uint64_t mImageCalls = 0;
};

}  // namespace lightlab::render
