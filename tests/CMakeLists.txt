# One gtest executable per folder; each folder tests one module (or the tool) through its public API.
bgonav_add_test_suite(world LIBS bgonav::world octomap)
bgonav_add_test_suite(validity LIBS bgonav::ompl_plugins)
bgonav_add_test_suite(planners LIBS bgonav::ompl_plugins)
bgonav_add_test_suite(baselines LIBS bgonav::ompl_plugins)
bgonav_add_test_suite(dwa LIBS bgonav::dwa)
bgonav_add_test_suite(harness LIBS bgonav::harness yaml-cpp nlohmann_json::nlohmann_json)
bgonav_add_test_suite(cli LIBS bgonav::harness nlohmann_json::nlohmann_json)
if(TARGET bgonav_cli_tests)
  add_dependencies(bgonav_cli_tests bgonav_cli)
  target_compile_definitions(bgonav_cli_tests PRIVATE BGONAV_CLI="$<TARGET_FILE:bgonav_cli>")
endif()
bgonav_add_test_suite(bench LIBS bgonav::harness nlohmann_json::nlohmann_json)
if(TARGET bgonav_bench_tests)
  add_dependencies(bgonav_bench_tests bgonav_cli)
  target_compile_definitions(bgonav_bench_tests PRIVATE BGONAV_CLI="$<TARGET_FILE:bgonav_cli>")
endif()
bgonav_add_test_suite(reproduce LIBS bgonav::harness nlohmann_json::nlohmann_json)
if(TARGET bgonav_reproduce_tests)
  add_dependencies(bgonav_reproduce_tests bgonav_cli)
  target_compile_definitions(bgonav_reproduce_tests PRIVATE BGONAV_CLI="$<TARGET_FILE:bgonav_cli>")
endif()

# Checks of the repository itself (shell scripts, not gtest): a clone holds everything it reads and its data
# match data/SHA256SUMS; the script that writes docs/anytime_long_runs.md assembles and re-measures sections.
find_program(BGONAV_GIT git)
if(BGONAV_GIT AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  add_test(NAME repository.self_contained
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/repository/self_contained.sh" "${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "bgonav: test repository.self_contained skipped, it needs git and a git checkout")
endif()
add_test(NAME repository.anytime_long_runs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/repository/anytime_long_runs_test.sh" "${PROJECT_SOURCE_DIR}")

# The replay page in a real browser (tests/browser): headless Chromium; skipped (exit 77) when it is not installed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET bgonav_cli)
  add_test(NAME browser.replay_page
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay_browser_test.py
            $<TARGET_FILE:bgonav_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(browser.replay_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
endif()

# A benchmark campaign on a single-node Slurm started by the test (tests/cluster): needs root, slurm-wlm and munge;
# skipped (exit 77) without them.
if(TARGET bgonav_cli)
  add_test(NAME cluster.slurm_campaign
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_campaign_test.sh $<TARGET_FILE:bgonav_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster.slurm_campaign PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS cluster)
endif()

# Replays the fuzzers' corpora and regression inputs (tests/fuzz); the fuzzers themselves need BGONAV_BUILD_FUZZERS.
bgonav_add_test_suite(fuzz LIBS bgonav::harness)
if(BGONAV_BUILD_FUZZERS)
  add_subdirectory(fuzz/targets)
endif()
