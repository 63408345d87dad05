# bgonav::harness — wires planners and controllers: simulation, sensor model, metrics, JSON/SVG output,
# and the `bgonav` command-line tool.
bgonav_add_library(harness PUBLIC_DEPS bgonav::ompl_plugins bgonav::dwa nlohmann_json::nlohmann_json PRIVATE_DEPS yaml-cpp CLI11::CLI11)

if(NOT TARGET bgonav::harness OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/bgonav_main.cpp)
  return()
endif()
add_executable(bgonav_cli tools/bgonav_main.cpp)
set_target_properties(bgonav_cli PROPERTIES OUTPUT_NAME bgonav RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(bgonav_cli PRIVATE bgonav::harness yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(bgonav_cli PRIVATE ${BGONAV_WARNINGS})
install(TARGETS bgonav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
