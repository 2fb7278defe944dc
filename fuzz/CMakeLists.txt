# libFuzzer harnesses of the readers of hostile input (configs, scenarios, checkpoints, frozen policies): bad input
# must be a tandem::UserError, anything else is a bug. Configure with clang and -DTANDEM_FUZZ=ON (scripts/fuzz.sh
# does, with -DTANDEM_SANITIZE=ON); the seed corpora are fuzz/corpus/<harness>/, the YAML dictionary fuzz/yaml.dict.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TANDEM_FUZZ needs clang (libFuzzer), e.g. CC=clang-14 CXX=clang++-14; this is ${CMAKE_CXX_COMPILER_ID}")
endif()
if(NOT TANDEM_SANITIZE)
  message(WARNING "TANDEM_FUZZ without TANDEM_SANITIZE finds crashes only, no memory errors or undefined behaviour")
endif()

# Coverage instrumentation of the libraries the harnesses reach (libtorch, yaml-cpp and Eigen's compiled parts are
# Debian's, uninstrumented).
foreach(lib tandem_core tandem_config tandem_terrain tandem_scenarios tandem_rl)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(tandem_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

tandem_fuzzer(fuzz_config tandem_config)
tandem_fuzzer(fuzz_scenario tandem_scenarios)
tandem_fuzzer(fuzz_mlp tandem_core)
tandem_fuzzer(fuzz_checkpoint tandem_rl ${TORCH_LIBRARIES})
# As tandem_rl: C++17 for torch's headers under clang (CMakeLists.txt).
set_target_properties(fuzz_checkpoint PROPERTIES CXX_STANDARD 17)
target_compile_options(fuzz_checkpoint PRIVATE -Wno-c++20-extensions)
add_custom_target(fuzzers DEPENDS fuzz_config fuzz_scenario fuzz_mlp fuzz_checkpoint)
