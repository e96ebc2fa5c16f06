# @brief Header-only vocabulary shared by ptf, assets, render and xr_app (errors, results).
add_library(wifixr_common INTERFACE)
target_include_directories(wifixr_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
