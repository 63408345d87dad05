# bgonav::commands: the subcommands of the `bgonav` tool (plan, sim, bench, reproduce); bgonav_cli: the tool.
bgonav_add_library(commands PUBLIC_DEPS bgonav::experiments bgonav::scenarios PRIVATE_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json)

if(NOT TARGET bgonav::commands)
  return()
endif()
add_executable(bgonav_cli tools/bgonav_main.cpp)
set_target_properties(bgonav_cli PROPERTIES OUTPUT_NAME bgonav RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(bgonav_cli PRIVATE bgonav::commands CLI11::CLI11)
target_compile_options(bgonav_cli PRIVATE ${BGONAV_WARNINGS})
install(TARGETS bgonav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
