find_package(GTest REQUIRED)
include(GoogleTest)

# Two lanes (README "Tests"): `ctest -L unit` runs the maths and parsing tests (no SUMO, no programs, under a
# minute); `ctest -L integration` runs real SUMO, the CPM network, the built programs and ../shared. A test
# file is a unit test when it is listed here; every other *_test.cpp is an integration test.
set(XPMARL_UNIT_TESTS
  action_propagator atomic_file bicycle_model cav_dynamics collision_attribution collision_checker
  communication_noise geometry_intersection geometry_polyline observation opponent_modeling path_tracker
  priority_ranker progress random_priority reward road_map run_metrics seed_statistics spawner)
set(XPMARL_RL_UNIT_TESTS gae networks ppo_loss rollout_protocol tanh_normal train_config zero_slots scenario_mixture rollout_auth rollout_socket
  runtime_actor)

# Splits the *_test.cpp files of DIR into UNIT_OUT (named in UNIT_NAMES) and INTEGRATION_OUT.
function(xpmarl_split_tests dir unit_names unit_out integration_out)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  set(unit "")
  set(integration "")
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    string(REGEX REPLACE "_test$" "" name ${name})
    if(name IN_LIST unit_names)
      list(APPEND unit ${source})
    else()
      list(APPEND integration ${source})
    endif()
  endforeach()
  set(${unit_out} ${unit} PARENT_SCOPE)
  set(${integration_out} ${integration} PARENT_SCOPE)
endfunction()

# One test binary per lane and library set; every test runs in its own process (libsumo holds one simulation
# per process).
function(xpmarl_test_binary target label timeout)
  add_executable(${target} ${ARGN})
  target_compile_definitions(${target} PRIVATE
    XPMARL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" XPMARL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout} LABELS ${label})
endfunction()

xpmarl_split_tests(${CMAKE_CURRENT_SOURCE_DIR} "${XPMARL_UNIT_TESTS}" unit_sources integration_sources)
xpmarl_test_binary(xpmarl_unit_tests unit 60 ${unit_sources})
target_link_libraries(xpmarl_unit_tests PRIVATE xpmarl xpmarl_evaluation GTest::gtest GTest::gtest_main)
xpmarl_test_binary(xpmarl_tests integration 600 ${integration_sources})
target_link_libraries(xpmarl_tests PRIVATE xpmarl_sumo_cli xpmarl_evaluation GTest::gtest GTest::gtest_main)
# The program tests (xpmarl_sumo_*, xpmarl_eval_*, program_cli_*) run the built binaries.
add_dependencies(xpmarl_tests xpmarl-sumo xpmarl-eval xpmarl-train xpmarl-imitate xpmarl-bench-env xpmarl-bench-cosim xpmarl-bench-xp xpmarl-seed-stats)

# Tests of the learning code link LibTorch; they live apart so the other test binaries stay torch-free.
if(TARGET xpmarl_rl)
  xpmarl_split_tests(${CMAKE_CURRENT_SOURCE_DIR}/rl "${XPMARL_RL_UNIT_TESTS}" rl_unit_sources rl_integration_sources)
  xpmarl_test_binary(xpmarl_rl_unit_tests unit 60 ${rl_unit_sources})
  target_link_libraries(xpmarl_rl_unit_tests PRIVATE xpmarl_rl xpmarl_training GTest::gtest GTest::gtest_main)
  # The decision-identity test runs the rollout collector in-process and xpmarl-sumo as a binary; the worker
  # tests run xpmarl-train, the imitation test xpmarl-imitate.
  xpmarl_test_binary(xpmarl_rl_tests integration 600 ${rl_integration_sources})
  target_link_libraries(xpmarl_rl_tests PRIVATE xpmarl_rl xpmarl_training GTest::gtest GTest::gtest_main)
  add_dependencies(xpmarl_rl_tests xpmarl-sumo xpmarl-train xpmarl-imitate)
endif()

# The Python module's tests (pytest, Debian python3-pytest), one CTest test per file, in the integration lane.
# pytest exits 5 when it collects no test: CTest counts that (as any non-zero exit) as a failure.
if(TARGET xpmarl_sumo)
  add_executable(xpmarl-test-env-trace python/env_trace_main.cpp)
  target_link_libraries(xpmarl-test-env-trace PRIVATE xpmarl_controllers)
  set_target_properties(xpmarl-test-env-trace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(xpmarl_tests xpmarl-test-env-trace xpmarl_sumo)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME PythonModule.${name}
             COMMAND /usr/bin/python3 -m pytest -p no:cacheprovider -v -rs ${test_file})
    set_tests_properties(PythonModule.${name} PROPERTIES LABELS integration TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;XPMARL_SOURCE_DIR=${CMAKE_SOURCE_DIR};XPMARL_BINARY_DIR=${CMAKE_BINARY_DIR};SUMO_HOME=/usr/share/sumo")
  endforeach()
endif()
