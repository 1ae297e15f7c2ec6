#include "app/OptionRules.h"

#include "app/CommandTable.h"
#include "core/LightModel.h"
#include "core/LightSpec.h"
#include "core/Parameters.h"
#include "core/Shapes.h"
#include "core/Translate.h"
#include "io/MeshFormat.h"

#include <cstdio>

namespace lightlab::app {

std::vector<std::string> unusedOptions(Command command, const IsGiven& o, const core::SceneState& s) {
    using core::ObjectKind;
    std::vector<std::string> notes;
    if (command == Command::View) return notes;
    const ObjectKind object = s.effectiveObject();
    const std::string_view objectName = core::objectName(object);
    auto unused = [&](const std::vector<std::string>& names, const std::string& why) {
        std::string list;
        for (const std::string& n : names)
            if (o(n)) list.append(list.empty() ? "" : ", ").append(n);
        if (!list.empty()) notes.push_back(core::fill(core::tr("%s changes nothing here: %s"), {list, why}));
    };
    if (object != ObjectKind::Pisanka)
        unused({"--pattern", "--ornament-edges"},
               core::fill(core::tr("the %s has no ornament (it decorates the pisanka)"), {objectName}));
    if (object != ObjectKind::Ellipsoid)
        unused({"--egg-a", "--egg-b"}, core::fill(core::tr("they shape the ellipsoid, not the %s"), {objectName}));
    if (s.isEgg() && o("--egg-species"))
        unused({"--egg-preset"}, core::tr("--egg-species gives the egg its measured shape, which replaces the preset's"));
    if (!s.isEgg())
        unused({"--egg-preset", "--egg-species", "--egg-length", "--egg-breadth", "--egg-shift", "--egg-d4"},
               core::fill(core::tr("they shape the eggs (hugelschaffer, universal-egg, pisanka), not the %s"), {objectName}));
    else if (!s.egg.species.empty())
        unused({"--egg-breadth", "--egg-shift", "--egg-d4"},
               core::fill(core::tr("the egg is a measured species' (%s): its breadth and shape are the table's"), {s.egg.species}));
    else if (object == ObjectKind::Hugelschaffer)
        unused({"--egg-d4"}, core::tr("Hugelschaffer's egg has no D (the universal egg and the pisanka do)"));
    if (object == ObjectKind::Cube)
        unused({"--stacks", "--slices", "--normals"}, core::tr("the cube has six flat faces, whatever they say"));
    if (command == Command::Export && o("--object"))
        unused({"--stage"}, core::tr("--object chooses the object, and export writes no lighting"));
    if (command == Command::Export) {  // the rows that are not the mesh's (Parameter::mesh), and the lights
        std::vector<std::string> picture{"--light"};
        for (const core::Parameter& p : core::parameters())
            if (!p.mesh) picture.push_back(optionName(p));
        unused(picture, core::tr("export writes the object's shape and colours, not a picture"));
        return notes;
    }
    if (command == Command::Check) {
        unused({"--width", "--height"}, core::tr("check draws at the size of the screenshot's drawable area"));
        unused({"--background"}, core::tr("check takes the background from the screenshot's border"));
        unused({"--samples"}, core::tr("check compares one sample a pixel, the exact equations"));
        unused({"--mistake"}, core::tr("check tries every mistake it knows"));
    }
    const core::Terms terms = s.effectiveTerms();
    const core::LightKind kind = s.lights[0].kind;
    if (s.stage == core::Stage::Ambient) {
        unused({"--light-dir", "--two-sided", "--normals", "--specular", "--shininess", "--specular-model"},
               core::tr("the ambient stage's eq. 1 is the ambient term alone"));
        if (terms.ambient) unused({"--terms"}, core::tr("the ambient stage keeps the ambient term alone"));
    } else if (!s.hasSpecular()) {
        unused({"--shininess", "--specular-model"}, !terms.specular ? core::tr("--terms leaves the specular term out")
                                                    : s.hasMaterial() ? core::tr("k_s is 0 (--specular-color): no highlight")
                                                                      : core::tr("k_s is 0 (--specular): no highlight"));
    }
    if (kind != core::LightKind::Directional && s.stage != core::Stage::Ambient)
        unused({"--light-dir"}, core::fill(core::tr("light 0 is a %s light: --light-dir is a directional light's (a spot's axis is "
                                                    "--spot-dir)"),
                                           {core::lightKindName(kind)}));
    if (s.stage == core::Stage::Ambient && kind == core::LightKind::Point && s.lights[0].attenuation == glm::vec3(1, 0, 0))
        unused({"--light-pos"},
               core::tr("in the ambient stage a point light without attenuation gives the same ambient share everywhere"));
    if (kind == core::LightKind::Directional)
        unused({"--attenuation", "--spot-angles"},
               core::tr("light 0 is directional: attenuation and spot angles are for point and spot lights (--light-pos, "
                        "--spot-dir)"));
    else if (kind == core::LightKind::Point)
        unused({"--spot-angles"}, core::tr("light 0 is a point light: the spot angles need --spot-dir"));
    if (!terms.ambient) unused({"--ambient"}, core::tr("--terms leaves the ambient term out"));
    return notes;
}

void exportNotes(CommandLine& c, bool realSize, const IsGiven& has) {
    if (io::meshFormatFromPath(c.output) != io::MeshFormat::Stl) return;
    std::string colours;
    for (const char* name : {"--object-color", "--pattern"})
        if (has(name)) colours.append(colours.empty() ? "" : ", ").append(name);
    if (!colours.empty())
        c.notes.push_back(core::fill(core::tr("%s changes nothing here: %s"),
                                     {colours, core::tr("an STL file holds the shape alone, no colours (OBJ, PLY and GLB keep them)")}));
    if (realSize) return;
    char size[32];
    const double length = c.state.objectLength() * c.scale;
    std::snprintf(size, sizeof size, "%.4g", length);
    const bool scale = c.scale == 1.0, species = c.state.isEgg() && !c.state.egg.species.empty();
    const std::string format =
        scale && species ? core::tr("the STL's %s is %s units long, which a slicer reads as %s mm: --scale S multiplies it, "
                                    "--real-size makes it the species' own")
        : scale          ? core::tr("the STL's %s is %s units long, which a slicer reads as %s mm: --scale S multiplies it")
        : species        ? core::tr("the STL's %s is %s units long, which a slicer reads as %s mm, --real-size makes it the "
                                    "species' own")
                         : core::tr("the STL's %s is %s units long, which a slicer reads as %s mm");
    c.notes.push_back(core::fill(format, {core::objectName(c.state.effectiveObject()), size, size}));
}

}  // namespace lightlab::app
