# The `coulomb2d` command.
find_package(CLI11 REQUIRED)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(coulomb2d ${app_sources})
target_link_libraries(coulomb2d PRIVATE coulomb2d::solver coulomb2d::orbits coulomb2d::continuation coulomb2d::reference
                      coulomb2d::outputs coulomb2d::sweep coulomb2d_repro coulomb2d_warnings
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(coulomb2d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(COULOMB2D_INSTALL)
  install(TARGETS coulomb2d EXPORT coulomb2dTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          COMPONENT coulomb2d_runtime)
endif()
