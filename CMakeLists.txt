cmake_minimum_required(VERSION 3.22)
project(lightlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# ccache where it is installed (scripts/deps.sh installs it): a build of a tree built before, or
# of another tree with the same flags, compiles only what changed.
find_program(LIGHTLAB_CCACHE ccache)
if(LIGHTLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LIGHTLAB_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIGHTLAB_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_BUILD_BENCH "Build the benchmarks (lightlab_bench)" ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(LIGHTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)  # giflib: Debian 12 ships no pkg-config file for it
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's libimgui-dev, its backends included
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp libwebpmux)  # libwebpmux: the animation encoder

# ---- libFuzzer targets (fuzz/, scripts/fuzz.sh; preset fuzz): clang only --------------------
# Every target is instrumented for coverage and ASan + UBSan; the fuzz executables link
# libFuzzer. toml++ is compiled in (header-only) instead of its shared library, so that its
# parser is instrumented too. Targets named in fuzz/ resolve at generate time.
option(LIGHTLAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang; see scripts/fuzz.sh)" OFF)
if(LIGHTLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LIGHTLAB_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set_target_properties(PkgConfig::TOMLPP PROPERTIES INTERFACE_COMPILE_OPTIONS ""
                        INTERFACE_COMPILE_DEFINITIONS "TOML_HEADER_ONLY=1" INTERFACE_LINK_LIBRARIES "")
  add_subdirectory(fuzz)
endif()

# The sources the native program and the web page (web/CMakeLists.txt) share.
include(cmake/Sources.cmake)
include(cmake/Embed.cmake)  # LIGHTLAB_SHADER_CPP, LIGHTLAB_PATTERN_CPP, LIGHTLAB_DATA_CPP, LIGHTLAB_CATALOGUE_CPP

# ---- core: no GL, no window ----------------------------------------------------------------
add_library(lightlab_core STATIC ${LIGHTLAB_CORE_SOURCES} ${LIGHTLAB_DATA_CPP} ${LIGHTLAB_CATALOGUE_CPP})
target_include_directories(lightlab_core PUBLIC src)
target_link_libraries(lightlab_core PUBLIC glm::glm)
target_compile_definitions(lightlab_core PUBLIC GLM_FORCE_CTOR_INIT GLM_ENABLE_EXPERIMENTAL)

# ---- io: PNG, GIF and WebP animations, mesh files (no GL) ----------------------------------
add_library(lightlab_io STATIC ${LIGHTLAB_IO_SOURCES}
  src/io/Png.cpp
  src/io/Jpeg.cpp
  src/io/Animation.cpp
  src/io/MeshFile.cpp
  ${LIGHTLAB_PATTERN_CPP}
)
target_link_libraries(lightlab_io PUBLIC lightlab_core PRIVATE PNG::PNG GIF::GIF PkgConfig::WEBP PkgConfig::TOMLPP)

# ---- render: GL only ------------------------------------------------------------------------
add_library(lightlab_render STATIC ${LIGHTLAB_RENDER_SOURCES} ${LIGHTLAB_SHADER_CPP})
target_link_libraries(lightlab_render PUBLIC lightlab_core PkgConfig::EPOXY)

# ---- platform: a GLFW window, an EGL headless context ---------------------------------------
add_library(lightlab_platform STATIC
  src/platform/EglContext.cpp
  src/platform/GlfwWindow.cpp
  src/platform/MemoryLimit.cpp
)
target_link_libraries(lightlab_platform PUBLIC lightlab_core PkgConfig::EPOXY glfw PkgConfig::IMGUI)

# ---- ui: the teacher's panel (Dear ImGui), GL-free but for its renderer ---------------------
# The font of the letters ProggyClean (Dear ImGui's own) lacks: data/fonts/SOURCE.md.
set(LIGHTLAB_FONT_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedFont.cpp)
add_custom_command(
  OUTPUT ${LIGHTLAB_FONT_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${LIGHTLAB_ROOT}/data/fonts/DejaVuSans-lightlab.ttf -DOUTPUT=${LIGHTLAB_FONT_CPP}
          -DNAMESPACE=lightlab::ui -DFUNCTION=embeddedFont -DHEADER=ui/Fonts.h -P ${LIGHTLAB_ROOT}/cmake/EmbedBinary.cmake
  DEPENDS ${LIGHTLAB_ROOT}/data/fonts/DejaVuSans-lightlab.ttf ${LIGHTLAB_ROOT}/cmake/EmbedBinary.cmake
  COMMENT "Embedding data/fonts/DejaVuSans-lightlab.ttf"
  VERBATIM)
add_library(lightlab_ui STATIC
  src/ui/Panel.cpp
  src/ui/ImGuiLayer.cpp
  src/ui/Label.cpp
  src/ui/Fonts.cpp
  ${LIGHTLAB_FONT_CPP}
)
target_link_libraries(lightlab_ui PUBLIC lightlab_core lightlab_io lightlab_render PkgConfig::IMGUI ${CMAKE_DL_LIBS})

# ---- app --------------------------------------------------------------------------------------
add_library(lightlab_app STATIC ${LIGHTLAB_APP_SOURCES}
  src/app/CommandSupport.cpp
  src/app/Headless.cpp
  src/app/VectorLabels.cpp
  src/app/ViewCommand.cpp
  src/app/RenderCommand.cpp
  src/app/ExportCommand.cpp
  src/app/ProbeCommand.cpp
  src/app/CheckCommand.cpp
  src/app/ClassReport.cpp
  src/app/EggsCommand.cpp
  src/app/CheckRenders.cpp
  src/app/WindowFrame.cpp
  src/app/EggFigure.cpp
)
target_link_libraries(lightlab_app PUBLIC lightlab_render lightlab_platform lightlab_io lightlab_ui CLI11::CLI11)

add_executable(lightlab src/app/main.cpp)
target_link_libraries(lightlab PRIVATE lightlab_app)

if(LIGHTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIGHTLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
