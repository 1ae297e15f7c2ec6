find_package(GTest REQUIRED)
include(GoogleTest)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(TINYOBJ REQUIRED IMPORTED_TARGET tinyobjloader)

# Tier 1: plain CPU tests (no GL context).
add_executable(lightlab_core_tests
  core/NormalsTest.cpp
  core/EllipsoidTest.cpp
  core/EggTest.cpp
  core/LightingTest.cpp
  core/LightModelTest.cpp
  core/ParametersTest.cpp
  core/InputTest.cpp
  core/GizmosTest.cpp
  core/SceneStateTest.cpp
  core/OrnamentTest.cpp
  core/ShaderSourceTest.cpp
  core/SpeciesTest.cpp
  core/MistakeTest.cpp
  core/TextTest.cpp
  core/MaterialsTest.cpp
  core/TranslateTest.cpp
)
target_include_directories(lightlab_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_core_tests PRIVATE lightlab_core lightlab_render GTest::gtest_main)
target_compile_definitions(lightlab_core_tests PRIVATE LIGHTLAB_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
                           LIGHTLAB_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(lightlab_core_tests PROPERTIES LABELS core)

# Tier 2: GL tests on a real headless context (EGL; Mesa llvmpipe where there is no GPU).
add_executable(lightlab_gl_tests
  gl/CubeProbeTest.cpp
  gl/RendererTest.cpp
  gl/GoldenTest.cpp
  gl/ProbeTest.cpp
  gl/LightModelProbeTest.cpp
  gl/FigureTest.cpp
  ui/PanelTest.cpp
  ui/FontsTest.cpp
  ui/WindowFrameTest.cpp
)
target_include_directories(lightlab_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_gl_tests PRIVATE lightlab_app GTest::gtest_main PkgConfig::STB)
# Under the sanitizers, processes that load Mesa run without LeakSanitizer: Mesa's driver is
# dlopen'ed and unloaded again at eglTerminate, so its never-freed caches are reported with no
# module to suppress them by. AddressSanitizer's other checks and UBSan stay on; the CPU tests
# keep leak checking.
set(LIGHTLAB_GL_ENV "")
if(LIGHTLAB_SANITIZE)
  set(LIGHTLAB_GL_ENV "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1")
endif()
target_compile_definitions(lightlab_gl_tests PRIVATE LIGHTLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(lightlab_gl_tests PROPERTIES LABELS gl ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# The command line, through the real binary; files read back by independent libraries
# (stb_image for PNG, tinyobjloader for OBJ).
add_executable(lightlab_cli_tests cli/CliTest.cpp cli/HostileTest.cpp cli/ProbeCliTest.cpp cli/SceneCliTest.cpp
               cli/CompareCliTest.cpp cli/EggsCliTest.cpp cli/FigureCliTest.cpp cli/CheckCliTest.cpp
               cli/HostileSecondTest.cpp cli/SameRulesTest.cpp cli/PolishCliTest.cpp)
target_include_directories(lightlab_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json REQUIRED)
find_package(assimp REQUIRED)
target_link_libraries(lightlab_cli_tests PRIVATE lightlab_core GTest::gtest_main PkgConfig::STB PkgConfig::TINYOBJ
                      nlohmann_json::nlohmann_json assimp::assimp)
target_compile_definitions(lightlab_cli_tests PRIVATE LIGHTLAB_BINARY="$<TARGET_FILE:lightlab>"
                           LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(lightlab_cli_tests lightlab)
gtest_discover_tests(lightlab_cli_tests PROPERTIES LABELS cli ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# Tier 3: the window under Xvfb, with real key presses from xdotool.
add_test(NAME window.keys_match_render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh $<TARGET_FILE:lightlab>)
set_tests_properties(window.keys_match_render PROPERTIES LABELS window TIMEOUT 400 ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# `lightlab check` on what a class hands in: the screenshots of a student's program written from
# the sheet alone (tests/student: C, GLFW, its own matrices; framebuffer, JPEG and twm desktop
# screenshots), a class's folder with --report and --csv read back, 300 screenshots.
add_test(NAME cli.student_program_checked
         COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/student/check_test.py
                 $<TARGET_FILE:lightlab> ${CMAKE_CURRENT_BINARY_DIR}/student-check)
set_tests_properties(cli.student_program_checked PROPERTIES LABELS cli TIMEOUT 600 ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# Mesh files read back by independent libraries: assimp (all four formats), tinyobjloader (OBJ),
# nlohmann::json for the glTF structure rules; GIF and WebP animations by Pillow (/usr/bin/python3
# with python3-pil).
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(lightlab_io_tests io/MeshFileTest.cpp io/MaterialExportTest.cpp io/PatternFileTest.cpp io/GlbTextureTest.cpp io/SceneFileTest.cpp
               io/AddressTest.cpp io/AnimationTest.cpp io/LinearTimeTest.cpp io/EveryRowTest.cpp)
target_include_directories(lightlab_io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_io_tests PRIVATE lightlab_io lightlab_app assimp::assimp nlohmann_json::nlohmann_json
                      PkgConfig::TINYOBJ PkgConfig::STB GTest::gtest_main)
gtest_discover_tests(lightlab_io_tests PROPERTIES LABELS io)

# The README's pictures: every `lightlab render ... -o docs/NAME.png` the README shows is rendered
# again and must equal docs/NAME.png pixel for pixel (scripts/readme-pictures.sh lists them).
add_test(NAME docs.readme_pictures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_pictures_test.sh $<TARGET_FILE:lightlab> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.readme_pictures PROPERTIES LABELS docs TIMEOUT 300 ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# The second renderer the check's tests use (tests/cli/independent_cube.py, numpy ray casting,
# written without lightlab's code) agrees with `lightlab render` on the cube, correct and with
# each mistake of --mistake, within 1/255 inside the faces.
add_test(NAME cli.independent_renderer_agrees
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/independent_cube_selftest.py $<TARGET_FILE:lightlab>)
add_test(NAME cli.independent_renderer_agrees_with_mistakes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/independent_cube_selftest.py $<TARGET_FILE:lightlab>
                 --mistakes --states 26)
set_tests_properties(cli.independent_renderer_agrees cli.independent_renderer_agrees_with_mistakes
                     PROPERTIES LABELS cli ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# The longest tests start first (a clean clone has no timings of an earlier run for CTest to order
# by), so that none of them runs alone at the end while the other core waits.
set_tests_properties(cli.student_program_checked window.keys_match_render docs.readme_pictures
                     cli.independent_renderer_agrees_with_mistakes PROPERTIES COST 1000)

# The lighting maps' images: bad ones refused in one line, every PNG kind and JPEG drawn as its texels.
add_test(NAME cli.texture_images
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/texture_images_test.py $<TARGET_FILE:lightlab>)
set_tests_properties(cli.texture_images PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# check on the materials chapters' mistakes, in pictures of the independent renderer
# (tests/cli/independent_cube.py, extended from MATERIALS.md without lightlab's code), and that
# renderer against lightlab on colours, maps, filters, wraps, gamma and the four mistakes.
add_test(NAME cli.check_materials_mistakes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_materials_test.py $<TARGET_FILE:lightlab>)
add_test(NAME cli.independent_renderer_agrees_with_materials
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/independent_materials_selftest.py $<TARGET_FILE:lightlab>)
set_tests_properties(cli.check_materials_mistakes cli.independent_renderer_agrees_with_materials
                     PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${LIGHTLAB_GL_ENV}")

# The languages (po/, core/Translate): the catalogues complete and valid, the template what the
# sources give; the pictures and numbers the same under three locales.
find_program(LIGHTLAB_MSGFMT msgfmt REQUIRED)
add_test(NAME i18n.catalogues COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/i18n/catalogues_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME i18n.locales_change_no_number
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/locale_test.sh $<TARGET_FILE:lightlab>)
set_tests_properties(i18n.catalogues i18n.locales_change_no_number PROPERTIES LABELS i18n TIMEOUT 300
                     ENVIRONMENT "${LIGHTLAB_GL_ENV}")
