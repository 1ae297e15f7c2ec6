# The sources the native build (CMakeLists.txt) and the web page's (web/CMakeLists.txt) share,
# relative to the repository's root. Native only: src/io/Png.cpp and MeshFile.cpp (libpng, the
# exports), src/platform, src/ui (Dear ImGui's library), the subcommands (src/app/*Command.cpp), the headless
# renderer and WindowFrame.cpp.
set(LIGHTLAB_ROOT ${CMAKE_CURRENT_LIST_DIR}/..)
set(LIGHTLAB_CORE_SOURCES
  src/core/Normals.cpp
  src/core/Revolution.cpp
  src/core/Shapes.cpp
  src/core/EggPresets.cpp
  src/core/Lighting.cpp
  src/core/LightModel.cpp
  src/core/Parameters.cpp
  src/core/Quantise.cpp
  src/core/ValueCheck.cpp
  src/core/NumberText.cpp
  src/core/LightSpec.cpp
  src/core/SceneBuild.cpp
  src/core/Ornament.cpp
  src/core/SceneState.cpp
  src/core/Input.cpp
  src/core/RayCast.cpp
  src/core/Gizmos.cpp
  src/core/Comparison.cpp
  src/core/Crop.cpp
  src/core/Text.cpp
  src/core/Presentation.cpp
  src/core/Species.cpp
  src/core/Mistake.cpp
  src/core/Check.cpp
  src/core/CheckHidden.cpp
  src/core/CheckSearch.cpp
  src/core/CheckMasks.cpp
  src/core/Materials.cpp
  src/core/Texture.cpp
  src/core/Translate.cpp
)
set(LIGHTLAB_IO_SOURCES
  src/io/AtomicFile.cpp
  src/io/InputFile.cpp
  src/io/MeshFormat.cpp
  src/io/PatternFile.cpp
  src/io/Toml.cpp
  src/io/SceneFile.cpp
)
set(LIGHTLAB_RENDER_SOURCES
  src/render/ShaderProgram.cpp
  src/render/GpuMesh.cpp
  src/render/Framebuffer.cpp
  src/render/Renderer.cpp
  src/render/OrnamentShader.cpp
  src/render/MapTexture.cpp
)
set(LIGHTLAB_APP_SOURCES
  src/app/Options.cpp
  src/app/Given.cpp
  src/app/Interpret.cpp
  src/app/OptionRules.cpp
  src/app/CommandTable.cpp
  src/app/OptionsReference.cpp
  src/app/Outputs.cpp
  src/app/Explain.cpp
  src/app/SceneView.cpp
  src/app/Address.cpp
  src/app/CheckReport.cpp
  src/app/Submissions.cpp
)
foreach(list LIGHTLAB_CORE_SOURCES LIGHTLAB_IO_SOURCES LIGHTLAB_RENDER_SOURCES LIGHTLAB_APP_SOURCES)
  list(TRANSFORM ${list} PREPEND ${LIGHTLAB_ROOT}/)
endforeach()
