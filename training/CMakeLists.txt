# xpmarl-train, xpmarl-imitate and their pieces. LibTorch translation units: fragment_collector, batch_stats,
# mappo_trainer and the rl library; the loops, config and CLI are torch-free.
add_library(xpmarl_training STATIC
  train_config.cpp scenario_mixture.cpp scenario_pool.cpp fragment_collector.cpp teacher_policy.cpp batch_stats.cpp
  mappo_trainer.cpp train_run.cpp imitation_run.cpp
  rollout_protocol.cpp rollout_auth.cpp rollout_server.cpp rollout_socket.cpp rollout_worker.cpp)
target_include_directories(xpmarl_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(OpenSSL REQUIRED)  # Debian libssl-dev: HMAC-SHA256 and random nonces of the rollout handshake
target_link_libraries(xpmarl_training PUBLIC xpmarl xpmarl_rl xpmarl_controllers PRIVATE OpenSSL::Crypto)
target_compile_definitions(xpmarl_training PRIVATE XPMARL_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sumo_net/scenarios"
  XPMARL_GENERATE="${CMAKE_BINARY_DIR}/xpmarl-generate")

add_executable(xpmarl-train train_main.cpp)
target_link_libraries(xpmarl-train PRIVATE xpmarl_training xpmarl_cli)
set_target_properties(xpmarl-train PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(xpmarl-imitate imitate_main.cpp)
target_link_libraries(xpmarl-imitate PRIVATE xpmarl_training xpmarl_cli)
set_target_properties(xpmarl-imitate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The resume test (tests/rl/train_resume_test.cpp) runs this binary: build it before the rl tests.
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL _xpmarl_train_test_dependency)
function(_xpmarl_train_test_dependency)
  if(TARGET xpmarl_rl_tests)
    add_dependencies(xpmarl_rl_tests xpmarl-train)
  endif()
endfunction()
