# The web page: lightlab's core, scene files, renderer and the address compiled to WebAssembly
# with Emscripten (Debian's package), WebGL 2 for OpenGL. Configured by scripts/web.sh:
#   emcmake cmake -S web -B build/web-build -G Ninja && cmake --build build/web-build
# It writes build/web/: index.html, page.js, page.css, lightlab.js, lightlab.wasm.
cmake_minimum_required(VERSION 3.22)
project(lightlab_web LANGUAGES CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is built with Emscripten: bash scripts/web.sh")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/Sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/Embed.cmake)

# The host's header-only libraries (GLM, toml++, CLI11) through a folder of links to just them:
# -I/usr/include would put the host's C library in front of Emscripten's.
set(HOST_HEADERS ${CMAKE_CURRENT_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${HOST_HEADERS})
foreach(dir glm toml++ CLI stb)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} is missing: bash scripts/deps.sh installs it")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${HOST_HEADERS}/${dir} SYMBOLIC)
endforeach()

add_executable(lightlab ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${LIGHTLAB_CORE_SOURCES} ${LIGHTLAB_IO_SOURCES}
               ${LIGHTLAB_RENDER_SOURCES} ${LIGHTLAB_APP_SOURCES} ${LIGHTLAB_SHADER_CPP} ${LIGHTLAB_PATTERN_CPP}
               ${LIGHTLAB_DATA_CPP} ${LIGHTLAB_CATALOGUE_CPP})
target_include_directories(lightlab PRIVATE ${LIGHTLAB_ROOT}/src ${CMAKE_CURRENT_BINARY_DIR}/generated ${HOST_HEADERS})
target_compile_definitions(lightlab PRIVATE GLM_FORCE_CTOR_INIT GLM_ENABLE_EXPERIMENTAL TOML_HEADER_ONLY=1
                           TOML_EXCEPTIONS=1)
# Errors are exceptions everywhere in lightlab (a bad value is a thrown ParameterError), so the
# module catches them: -fexceptions when compiling and linking.
target_compile_options(lightlab PRIVATE -Wall -Wextra -fexceptions)
set(EXPORTS _main _ll_init _ll_load _ll_resize _ll_draw _ll_key _ll_drag _ll_wheel _ll_click _ll_probe _ll_query
    _ll_title _ll_width _ll_height _ll_gizmos _ll_parameters _ll_set _ll_set_lights _ll_scene _ll_load_scene
    _ll_load_pattern _ll_load_image _ll_benchmark _ll_equation _ll_keys _ll_set_language _ll_languages _ll_translate _malloc _free)
list(JOIN EXPORTS "," EXPORT_LIST)
target_link_options(lightlab PRIVATE -fexceptions -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
                    -sENVIRONMENT=web -sEXPORTED_FUNCTIONS=[${EXPORT_LIST}]
                    -sEXPORTED_RUNTIME_METHODS=[ccall,cwrap,UTF8ToString,HEAPU8] -sEXIT_RUNTIME=0)
set_target_properties(lightlab PROPERTIES SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${LIGHTLAB_ROOT}/build/web)

# The page around the module.
foreach(file index.html page.js page.css)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${file} ${LIGHTLAB_ROOT}/build/web/${file} COPYONLY)
endforeach()
