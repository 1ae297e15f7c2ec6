# Files embedded as raw strings at build time: the shaders and the pattern presets, for the
# native build and the web page's alike; and the data files (the species' eggs) (after cmake/Sources.cmake, which sets LIGHTLAB_ROOT).
set(LIGHTLAB_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake)
# lightlab_embed(OUTPUT_VAR NAMESPACE FUNCTION HEADER FILES...)
function(lightlab_embed output namespace function header)
  string(REPLACE ";" "|" inputs "${ARGN}")
  get_filename_component(stem "${header}" NAME_WE)
  set(cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/${stem}.cpp)
  add_custom_command(
    OUTPUT ${cpp}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${cpp} "-DINPUTS=${inputs}" -DNAMESPACE=${namespace} -DFUNCTION=${function}
            -DHEADER=${header} -P ${LIGHTLAB_EMBED_SCRIPT}
    DEPENDS ${ARGN} ${LIGHTLAB_EMBED_SCRIPT}
    COMMENT "Embedding ${header}"
    VERBATIM)
  set(${output} ${cpp} PARENT_SCOPE)
endfunction()

file(GLOB LIGHTLAB_SHADERS CONFIGURE_DEPENDS ${LIGHTLAB_ROOT}/shaders/*.glsl
     ${LIGHTLAB_ROOT}/shaders/*.vert ${LIGHTLAB_ROOT}/shaders/*.frag)
lightlab_embed(LIGHTLAB_SHADER_CPP lightlab::render embeddedShader render/EmbeddedShaders.h ${LIGHTLAB_SHADERS})
file(GLOB LIGHTLAB_PATTERNS CONFIGURE_DEPENDS ${LIGHTLAB_ROOT}/patterns/*.toml)
lightlab_embed(LIGHTLAB_PATTERN_CPP lightlab::io embeddedPattern io/EmbeddedPatterns.h ${LIGHTLAB_PATTERNS})

lightlab_embed(LIGHTLAB_DATA_CPP lightlab::core embeddedData core/EmbeddedData.h
               ${LIGHTLAB_ROOT}/data/stoddard2017/egg-shape-by-species.csv
               ${LIGHTLAB_ROOT}/data/materials/teapots-materials.csv)
# The catalogues of the languages other than English (po/LANG.po, gettext's source format, read by
# core/Translate.cpp): a language more is a file more.
file(GLOB LIGHTLAB_CATALOGUES CONFIGURE_DEPENDS ${LIGHTLAB_ROOT}/po/*.po)
lightlab_embed(LIGHTLAB_CATALOGUE_CPP lightlab::core embeddedCatalogue core/EmbeddedCatalogues.h ${LIGHTLAB_CATALOGUES})
# The species' table is one literal of 125 kB (and a catalogue about as long), longer than the 65,536 characters a compiler must
# take (all of them take it): not a warning worth reading in the pedantic builds.
set_source_files_properties(${LIGHTLAB_DATA_CPP} ${LIGHTLAB_CATALOGUE_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
