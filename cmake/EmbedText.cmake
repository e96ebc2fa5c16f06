# @brief Embed text files (GLSL) into a target as `ptf::EmbeddedText` arrays for run-time splicing.
#
# wifixr_embed_text(TARGET t SYMBOL name FILES a.glsl b.frag)
# Generates ${CMAKE_CURRENT_BINARY_DIR}/embedded/<name>.cpp defining
#   `extern const wifixr::ptf::EmbeddedText <name>[]` and `extern const std::size_t <name>_count`
# (file name without folder, full text), rebuilt whenever a listed file changes.
set(WIFIXR_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedTextScript.cmake)
function(wifixr_embed_text)
  cmake_parse_arguments(ARG "" "TARGET;SYMBOL" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded/${ARG_SYMBOL}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSYMBOL=${ARG_SYMBOL} "-DFILES=${ARG_FILES}" -P ${WIFIXR_EMBED_SCRIPT}
    DEPENDS ${ARG_FILES} ${WIFIXR_EMBED_SCRIPT}
    COMMENT "embed ${ARG_SYMBOL}"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${out})
endfunction()

# wifixr_embed_header(TARGET t FILE page.html HEADER dir/name.hpp SYMBOL kName NAMESPACE ns)
# Generates ${CMAKE_CURRENT_BINARY_DIR}/generated/<HEADER> defining
#   `inline constexpr std::string_view <SYMBOL>` (in namespace ns) with FILE's whole text,
# rebuilt whenever FILE changes, and puts that generated/ folder on t's private include path.
set(WIFIXR_EMBED_HEADER_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedHeaderScript.cmake)
function(wifixr_embed_header)
  cmake_parse_arguments(ARG "" "TARGET;FILE;HEADER;SYMBOL;NAMESPACE" "" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${ARG_HEADER})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DFILE=${ARG_FILE} -DSYMBOL=${ARG_SYMBOL} -DNAMESPACE=${ARG_NAMESPACE}
            -P ${WIFIXR_EMBED_HEADER_SCRIPT}
    DEPENDS ${ARG_FILE} ${WIFIXR_EMBED_HEADER_SCRIPT}
    COMMENT "embed ${ARG_HEADER}"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${out})
  target_include_directories(${ARG_TARGET} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
endfunction()
