cmake_minimum_required(VERSION 3.18)
project(xpmarl_sumo LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(SUMO REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)  # Debian libcli11-dev: every program's command line (cli/cli.h), not the library

# The library: every layer of src/ but rl (geometry, map, sim, io, env, xp). Torch-free.
file(GLOB XPMARL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.cpp)
list(FILTER XPMARL_SOURCES EXCLUDE REGEX "/src/rl/")
add_library(xpmarl STATIC ${XPMARL_SOURCES})
target_include_directories(xpmarl PUBLIC ${CMAKE_SOURCE_DIR}/src)
# The Python module (python/) links the libraries into a shared object.
set_target_properties(xpmarl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(xpmarl PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      SUMO::libsumocpp SUMO::libtracicpp Threads::Threads)

# The learning code (src/rl): the only place that includes LibTorch (12 s and 1.1 GB per translation unit).
find_package(Torch REQUIRED)
file(GLOB XPMARL_RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/rl/*.cpp)
if(XPMARL_RL_SOURCES)
  add_library(xpmarl_rl STATIC ${XPMARL_RL_SOURCES})
  target_link_libraries(xpmarl_rl PUBLIC xpmarl ${TORCH_LIBRARIES})
  set_target_properties(xpmarl_rl PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # LibTorch's headers are not warning-clean under -Wextra; keep our own code strict, theirs as system headers.
  target_include_directories(xpmarl_rl SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
endif()

# xpmarl-generate: the scenario generator (Python 3 on SUMO's netgenerate/randomTrips/sumolib), as a command.
file(WRITE ${CMAKE_BINARY_DIR}/xpmarl-generate
     "#!/bin/sh\nexec /usr/bin/python3 \"${CMAKE_SOURCE_DIR}/sumo_net/xpmarl_generate.py\" \"$@\"\n")
file(CHMOD ${CMAKE_BINARY_DIR}/xpmarl-generate PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
     GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

add_subdirectory(cli)
add_subdirectory(controllers)
add_subdirectory(training)
add_subdirectory(evaluation)
add_subdirectory(python)

enable_testing()
add_subdirectory(tests)
