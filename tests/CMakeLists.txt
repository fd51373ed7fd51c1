find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB XPMARL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(xpmarl_tests ${XPMARL_TEST_SOURCES})
target_link_libraries(xpmarl_tests PRIVATE xpmarl_controllers GTest::gtest GTest::gtest_main)
# Tests find the project's files through the source tree and ../shared beside it.
target_compile_definitions(xpmarl_tests PRIVATE
  XPMARL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  XPMARL_BINARY_DIR="${CMAKE_BINARY_DIR}")
# The program tests (xpmarl_sumo_*, xpmarl_eval_*, program_cli_*) run the built binaries.
add_dependencies(xpmarl_tests xpmarl-sumo xpmarl-eval xpmarl-train xpmarl-bench-env xpmarl-bench-cosim xpmarl-bench-xp)
# Every test in its own process: libsumo holds one simulation per process.
gtest_discover_tests(xpmarl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Tests of the learning code link LibTorch; they live apart so the main test binary stays torch-free.
file(GLOB XPMARL_RL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rl/*_test.cpp)
if(XPMARL_RL_TEST_SOURCES AND TARGET xpmarl_rl)
  add_executable(xpmarl_rl_tests ${XPMARL_RL_TEST_SOURCES})
  # The decision-identity test runs the rollout collector in-process and xpmarl-sumo as a binary.
  target_link_libraries(xpmarl_rl_tests PRIVATE xpmarl_rl xpmarl_training GTest::gtest GTest::gtest_main)
  add_dependencies(xpmarl_rl_tests xpmarl-sumo)
  target_compile_definitions(xpmarl_rl_tests PRIVATE
    XPMARL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" XPMARL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(xpmarl_rl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
