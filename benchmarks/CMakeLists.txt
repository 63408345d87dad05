# Each benchmarks/*.cpp is one program that prints figures side by side with its peers.
# They are built with the project but not run by the tests.
if(NOT TARGET bgonav::harness)
  return()
endif()
file(GLOB benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${benchmark_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bgonav::harness yaml-cpp nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    BGONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BGONAV_DATA_DIR="${BGONAV_DATA_DIR}")
  target_compile_options(${name} PRIVATE ${BGONAV_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()
