cmake_minimum_required(VERSION 3.25)
project(tandem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Sanitized builds (scripts/sanitize.sh, the fuzzers of fuzz/): ASan and UBSan on everything built here; the
# Debian libraries (libtorch, yaml-cpp, MuJoCo, ...) stay uninstrumented.
option(TANDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TANDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# The Python module (python/) links the static libraries into a shared object, so they are built position-
# independent; not under TANDEM_SANITIZE: an ASan-instrumented .so cannot load into an uninstrumented python.
option(TANDEM_PYTHON "Build the Python module tandem into build/python (python/)" ON)
if(TANDEM_PYTHON AND TANDEM_SANITIZE)
  message(STATUS "python: the tandem Python module is not built with TANDEM_SANITIZE (an ASan .so cannot load into "
                 "an uninstrumented python)")
  set(TANDEM_PYTHON OFF)
endif()

# One static library per module; the link lines below are the one-way data flow (docs/design.md, "Architecture").
function(tandem_module name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "_config\\.cpp$")  # a module's config section builds into tandem_config
  if(srcs)
    add_library(tandem_${name} STATIC ${srcs})
    target_include_directories(tandem_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(tandem_${name} PUBLIC ${ARGN})
    set_target_properties(tandem_${name} PROPERTIES POSITION_INDEPENDENT_CODE ${TANDEM_PYTHON})
  else()  # a header-only module
    add_library(tandem_${name} INTERFACE)
    target_include_directories(tandem_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(tandem_${name} INTERFACE ${ARGN})
  endif()
endfunction()

tandem_module(core Eigen3::Eigen yaml-cpp fmt::fmt)
# Every module owns its config section (src/<module>/<module>_config.{h,cpp}: a plain struct and its reader);
# they build into one library on core alone, with the assembly in src/config, so any module may read any section.
file(GLOB config_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*_config.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/config/*.cpp)
add_library(tandem_config STATIC ${config_srcs})
target_include_directories(tandem_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tandem_config PUBLIC tandem_core)
set_target_properties(tandem_config PROPERTIES POSITION_INDEPENDENT_CODE ${TANDEM_PYTHON})
tandem_module(terrain tandem_config)
tandem_module(paths tandem_terrain)
tandem_module(scenarios tandem_terrain)
tandem_module(sim tandem_terrain mujoco::mujoco)
tandem_module(env tandem_sim tandem_paths tandem_scenarios Threads::Threads)
# The deployed high level of paper V (object frame, elevation maps, 20 Hz loop, simulated onboard sensing); torch-free.
tandem_module(deploy tandem_env)
# ONNX export of the frozen policies (`tandem export --format onnx`, docs/onnx.md): the ModelProto is written with
# Debian's ONNX and protobuf libraries (libonnx-dev, libprotobuf-dev), which reach only this module.
find_package(Protobuf REQUIRED)
find_package(ONNX REQUIRED)
tandem_module(export tandem_core)
target_link_libraries(tandem_export PRIVATE onnx onnx_proto protobuf::libprotobuf)
tandem_module(viz tandem_paths tandem_scenarios PkgConfig::CAIRO)
# The reduced-order model's system identification (the fit behind `tandem sysid`); bench measures what it fits.
tandem_module(sysid tandem_sim)
tandem_module(bench tandem_env tandem_sysid)
# The learner; libtorch stays private to it (Debian: /usr/lib/x86_64-linux-gnu/cmake/Torch). Torch's usage
# requirements (include dirs, -D_GLIBCXX_USE_CXX11_ABI=1) reach only tandem_rl and rl_tests.
find_package(Torch REQUIRED)
tandem_module(rl tandem_config)
target_link_libraries(tandem_rl PRIVATE ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
# Data-parallel training over libtorch's c10d ProcessGroupGloo (exported by Debian's libtorch 1.13); its headers
# need libgloo-dev and USE_C10D_GLOO, for rl/distributed.cpp alone. OFF: `train --distributed` is a UserError.
option(TANDEM_DISTRIBUTED "Data-parallel training over c10d Gloo (needs libgloo-dev)" ON)
if(TANDEM_DISTRIBUTED)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/rl/distributed.cpp
                              PROPERTIES COMPILE_DEFINITIONS "USE_C10D_GLOO;USE_DISTRIBUTED")
endif()
# The sampling-based baseline on OMPL (Debian: /usr/share/ompl/cmake); OMPL stays private to it.
find_package(ompl REQUIRED)
tandem_module(planner tandem_env)
target_include_directories(tandem_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
# Only libompl itself: the config's list names Boost -dev libraries (libboost_serialization.so) that libompl's
# own runtime dependencies already cover.
list(GET OMPL_LIBRARIES 0 TANDEM_OMPL_LIBRARY)
target_link_libraries(tandem_planner PRIVATE ${TANDEM_OMPL_LIBRARY})
tandem_module(eval tandem_env tandem_deploy tandem_planner nlohmann_json::nlohmann_json)
tandem_module(train tandem_env tandem_rl)
tandem_module(report tandem_eval tandem_viz nlohmann_json::nlohmann_json)
# `tandem render`: MuJoCo's renderer offscreen in a headless EGL context (Mesa surfaceless), frames piped to ffmpeg.
# EGL and OpenGL (Debian: libegl-dev libopengl-dev) reach only this module.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
tandem_module(render tandem_env nlohmann_json::nlohmann_json)
target_link_libraries(tandem_render PRIVATE OpenGL::EGL OpenGL::OpenGL)

# The CLI: main.cpp dispatches, one app/<group>_verbs.cpp per verb group registers its subcommands.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(tandem ${app_srcs})
target_link_libraries(tandem PRIVATE tandem_viz tandem_bench tandem_train tandem_eval tandem_report tandem_planner tandem_env nlohmann_json::nlohmann_json)
target_link_libraries(tandem PRIVATE spdlog::spdlog)
target_link_libraries(tandem PRIVATE tandem_render tandem_export)
target_compile_definitions(tandem PRIVATE TANDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(tandem_benchmarks benchmarks/env_benchmark.cpp benchmarks/relief_benchmark.cpp)
target_link_libraries(tandem_benchmarks PRIVATE tandem_env benchmark::benchmark)
target_compile_definitions(tandem_benchmarks PRIVATE TANDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

enable_testing()
include(GoogleTest)
# A test script CTest runs: a missing one (renamed, deleted) is a configure error, never a test that drops out.
function(tandem_test_script path)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${path})
    message(FATAL_ERROR "${path} is missing: rename or remove its add_test in CMakeLists.txt too")
  endif()
endfunction()
# One test binary per module, derived from the tree: tests/<module>/<file>_test.cpp mirrors
# src/<module>/<file>.cpp, and every folder of tests/ holding *_test.cpp must name a module of src/.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*)
foreach(dir ${test_dirs})
  file(GLOB test_srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT IS_DIRECTORY ${dir} OR NOT test_srcs)
    continue()  # CLI scripts (tests/app), pytest (tests/python, tests/ros), helpers (tests/support)
  endif()
  get_filename_component(module ${dir} NAME)
  if(NOT TARGET tandem_${module})
    message(FATAL_ERROR "tests/${module}/ holds GoogleTest files but src/${module}/ is no module (tandem_${module})")
  endif()
  add_executable(${module}_tests ${test_srcs})
  target_link_libraries(${module}_tests PRIVATE tandem_${module} GTest::gtest_main)
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(${module}_tests PRIVATE TANDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endforeach()
if(TARGET rl_tests)
  target_link_libraries(rl_tests PRIVATE ${TORCH_LIBRARIES})  # tests may use torch as an oracle
endif()
tandem_test_script(tests/app/cli_exit_codes.cmake)
add_test(NAME cli_exit_codes
         COMMAND ${CMAKE_COMMAND} -DTANDEM=$<TARGET_FILE:tandem> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/app/cli_exit_codes.cmake)
# Data-parallel training from the command line: `tandem launch`, and a killed rank stopping the other.
if(TANDEM_DISTRIBUTED)
  tandem_test_script(tests/train/distributed_cli.sh)
  add_test(NAME train_distributed_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/train/distributed_cli.sh $<TARGET_FILE:tandem>
                   ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(train_distributed_cli PROPERTIES TIMEOUT 240)
endif()
# results/README.md names everything under results/; scripts/regenerate_results.sh dry-runs every target.
tandem_test_script(tests/app/results_index.cmake)
add_test(NAME results_index COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                                    -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/app/results_index.cmake)
# docs/cli.md keeps every verb's flags in step with the CLI's --help (scripts/cli_docs.sh regenerates it).
tandem_test_script(tests/app/cli_docs.cmake)
add_test(NAME cli_docs
         COMMAND ${CMAKE_COMMAND} -DTANDEM=$<TARGET_FILE:tandem> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/app/cli_docs.cmake)
set_tests_properties(cli_docs PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)  # spares tandem's restart
# The exported ONNX graphs in ONNX Runtime (tests/export/onnx_runtime.sh): the shipped policies' actions on
# observations recorded from rollouts (onnx_record) against tandem's; skipped, saying why, without node or
# onnxruntime-node (TANDEM_ORT_DIR, where scripts/setup.sh installs it).
tandem_test_script(tests/export/onnx_runtime.sh)
set(TANDEM_ORT_DIR "/opt/tandem-ort" CACHE PATH "npm prefix holding node_modules/onnxruntime-node (scripts/setup.sh)")
find_program(TANDEM_NODE node)
add_executable(onnx_record tests/export/onnx_record.cpp)
target_link_libraries(onnx_record PRIVATE tandem_train tandem_env nlohmann_json::nlohmann_json)
add_test(NAME onnx_runtime
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/export/onnx_runtime.sh $<TARGET_FILE:tandem>
                 $<TARGET_FILE:onnx_record> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/onnx_runtime)
set(onnx_runtime_env TANDEM_ORT_DIR=${TANDEM_ORT_DIR} TANDEM_NODE=${TANDEM_NODE})
if(TANDEM_PYTHON)  # docs/onnx.md's example drives the Python module's VecEnv
  list(APPEND onnx_runtime_env TANDEM_PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/python)
endif()
set_tests_properties(onnx_runtime PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "${onnx_runtime_env}")

# libtorch 1.13's headers are C++20 that GCC takes and clang 14 does not (std::vector of the then incomplete
# c10::IValue in ATen/core/List.h, pytorch#97689): under clang (scripts/sanitize.sh, fuzz/), torch's users are C++17.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  foreach(target tandem_rl rl_tests)
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
      target_compile_options(${target} PRIVATE -Wno-c++20-extensions)  # clang takes `= default` comparisons
    endif()
  endforeach()
endif()

# The Python module and its pytest tests (python/CMakeLists.txt).
if(TANDEM_PYTHON)
  add_subdirectory(python)
endif()

# libFuzzer harnesses of the file readers (clang only; scripts/fuzz.sh builds and runs them).
if(TANDEM_FUZZ)
  add_subdirectory(fuzz)
endif()

# The ROS 1 node tandem_ros and the simulated robot pair tandem_ros_sim (ros/CMakeLists.txt: option TANDEM_ROS, ON
# when Debian's ROS 1 packages are found, OFF under TANDEM_SANITIZE).
add_subdirectory(ros)
