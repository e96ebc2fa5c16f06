# @brief Warning and sanitizer flags applied to project targets only (not to third-party code).
add_library(wifixr_options INTERFACE)
target_compile_options(wifixr_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(WIFIXR_WERROR)
  target_compile_options(wifixr_options INTERFACE -Werror)
endif()
if(WIFIXR_SANITIZE)
  set(_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_compile_options(wifixr_options INTERFACE ${_san})
  target_link_options(wifixr_options INTERFACE ${_san})
endif()

# wifixr_module(NAME): common settings for one module library target.
function(wifixr_module name)
  target_link_libraries(${name} PRIVATE wifixr_options)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()
