# Output folders that are replaced whole or not at all, and programs run without a shell
# (docs/outputs.md): the commands (`coulomb2d run --out`, `reproduce`) and the figure
# reproductions write through this library.
file(GLOB outputs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_outputs ${outputs_sources})
add_library(coulomb2d::outputs ALIAS coulomb2d_outputs)
target_include_directories(coulomb2d_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb2d_outputs PRIVATE coulomb2d_warnings)
