// `lightlab export`: the object as a mesh file (OBJ, PLY, STL, GLB).
#include "app/CommandSupport.h"
#include "app/Commands.h"
#include "core/Materials.h"
#include "core/Ornament.h"
#include "core/Shapes.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/MeshFile.h"
#include "io/MeshFormat.h"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace lightlab::app {

int runExport(const CommandLine& c) {
    const core::MeshParams params = core::meshParams(c.state);
    core::Mesh mesh = withMemory(core::fill(core::tr("building the %s mesh"), {core::objectName(params.object)}),
                                 meshBytes(c.state), meshAdvice(c.state), [&] { return core::makeObjectMesh(params); });
    const io::MeshFormat format = *io::meshFormatFromPath(c.output);  // checked with the options
    io::MeshFileOptions options{c.scale, nullptr};
    // MATERIALS.md's colours as the file's material (OBJ's .mtl, GLB's material); the vertex
    // colours then are k_d, which PLY keeps.
    io::MeshMaterial material;
    if (c.state.hasMaterial()) {
        const glm::vec3 cm = params.color;
        material.ambient = c.state.effectiveAmbientColor().value_or(cm);
        material.diffuse = c.state.effectiveDiffuseColor().value_or(cm);
        material.specular = c.state.effectiveSpecularColor();
        material.emission = c.state.emission;
        material.shininess = c.state.shininess;
        if (c.state.material) material.name = std::string(core::MATERIAL_NAMES[std::size_t(*c.state.material)]);
        const core::Textures& maps = c.state.textures;
        material.diffuseMap = maps.diffuse.image.get();
        material.specularMap = maps.specular.image.get();
        material.emissionMap = maps.emission.image.get();
        material.repeat = maps.repeat;
        material.wrap = maps.wrap;
        // A glTF's base colour texture: the diffuse map (the pisanka's baked ornament comes first).
        // (A pisanka's glTF keeps its ornament's texture: its diffuse map is not written there.)
        if (format == io::MeshFormat::Glb && c.state.ornament()) material.diffuseMap = nullptr;
        if (format == io::MeshFormat::Glb && material.diffuseMap) options.texture = material.diffuseMap;
        if (!c.state.ornament())
            for (core::Vertex& v : mesh.vertices) v.color = material.diffuse;
        if (format == io::MeshFormat::Obj || format == io::MeshFormat::Glb) options.material = &material;
    }
    core::Image texture;
    if (const core::Ornament* ornament = c.state.ornament()) {
        const float length = float(c.state.objectLength());
        if (format == io::MeshFormat::Glb) {
            // A glTF takes the ornament as a texture (and then no vertex colours), crisp at any
            // tessellation: 2048 texels around, 1024 along, finer than the window shows an egg.
            texture = withMemory(core::tr("baking the ornament's texture"), std::size_t(2048) * 1024 * 4,
                                 core::fill(core::tr("%s, or raise ulimit -v"), {meshAdvice(c.state)}), [&] {
                return core::bakeOrnamentTexture(*ornament, core::objectProfile(params), params.color, length, 2048, 1024);
            });
            options.texture = &texture;
        } else {
            // The other formats: vertex colours, on the same last dye as the picture (--object-color).
            core::Ornament dyed = *ornament;
            dyed.background = params.color;
            core::bakeOrnament(mesh, dyed, length);
        }
    }
    if (mesh.triangleCount() > 1'000'000)  // seconds of work: say so before it starts
        std::cerr << "lightlab: "
                  << core::fill(core::trn("writing %d triangle to %s ...", "writing %d triangles to %s ...",
                                          static_cast<long long>(mesh.triangleCount())),
                                {absolute(c.output)})
                  << std::endl;
    withMemory(core::fill(core::tr("writing %s"), {core::quoted(c.output)}), 0, meshAdvice(c.state),
               [&] { io::writeMesh(c.output, mesh, format, options); });
    // The parentheses after "wrote": what the file holds, each part in its own words.
    std::vector<std::string> parts{std::string(core::objectName(params.object)),
                                   core::trn("%d vertex", "%d vertices", static_cast<long long>(mesh.vertices.size())),
                                   core::trn("%d triangle", "%d triangles", static_cast<long long>(mesh.triangleCount()))};
    if (c.scale != 1.0) {
        std::ostringstream scale;  // as a stream writes it
        scale << c.scale;
        parts.push_back(core::fill(core::tr("scaled by %s"), {scale.str()}));
    }
    if (options.texture == &texture)
        parts.push_back(core::fill(core::tr("the ornament as a %s x %s texture"),
                                   {std::to_string(texture.width), std::to_string(texture.height)}));
    else if (options.texture)
        parts.push_back(core::tr("the diffuse map as its texture"));
    if (options.material && format == io::MeshFormat::Obj) {
        // The .mtl's path as a stream writes a std::filesystem::path: absolute, in double quotes.
        std::ostringstream library;
        library << std::filesystem::absolute(io::materialLibraryPath(c.output));
        parts.push_back(core::fill(core::tr("its material %s in %s"), {material.name, library.str()}));
    }
    else if (options.material)
        parts.push_back(core::fill(core::tr("its material %s"), {material.name}));
    std::string list;
    for (const std::string& part : parts) list.append(list.empty() ? "" : ", ").append(part);
    std::cout << "lightlab: " << core::fill(core::tr("wrote %s (%s)"), {absolute(c.output), list}) << std::endl;
    return 0;
}

}  // namespace lightlab::app
