# libFuzzer targets (configure with -DSERVOTREE_BUILD_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
# Not built in CI; see docs/fuzzing.md for how to run them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SERVOTREE_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
foreach(target fuzz_xml fuzz_script)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE ${fuzz_flags})
  target_link_libraries(${target} PRIVATE servotree::engine)
endforeach()
# The engine itself is instrumented too, so the fuzzer sees its branches.
target_compile_options(servotree_engine PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_options(servotree_engine PRIVATE -fsanitize=address,undefined)
