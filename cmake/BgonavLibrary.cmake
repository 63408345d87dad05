# bgonav_add_library(<module> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds <module>/src/*.cpp into target bgonav_<module> (alias and export name bgonav::<module>),
# with public headers in <module>/include/bgonav/<module>/.
function(bgonav_add_library module)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  set(target bgonav_${module})
  # While the tree is being built up a module may have no sources yet; skip it and its dependents.
  if(NOT sources)
    message(STATUS "bgonav: module ${module} has no sources yet, skipped")
    return()
  endif()
  foreach(dep ${ARG_PUBLIC_DEPS})
    if(dep MATCHES "^bgonav::" AND NOT TARGET ${dep})
      message(STATUS "bgonav: module ${module} skipped, it needs ${dep}")
      return()
    endif()
  endforeach()
  add_library(${target} ${sources})
  add_library(bgonav::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module} OUTPUT_NAME bgonav_${module}
    POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(${target} PRIVATE ${BGONAV_WARNINGS})
  install(TARGETS ${target} EXPORT bgonavTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# bgonav_add_test_suite(<folder> LIBS ...): tests/<folder>/*.cpp -> one gtest executable.
function(bgonav_add_test_suite folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(target bgonav_${folder}_tests)
  foreach(lib ${ARG_LIBS})
    if(lib MATCHES "^bgonav::" AND NOT TARGET ${lib})
      message(STATUS "bgonav: test suite ${folder} skipped, it needs ${lib}")
      return()
    endif()
  endforeach()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  # Helpers shared by several suites are included as "support/<file>.h" from tests/support/.
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${target} PRIVATE
    BGONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BGONAV_DATA_DIR="${BGONAV_DATA_DIR}"
    BGONAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_compile_options(${target} PRIVATE ${BGONAV_WARNINGS})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
