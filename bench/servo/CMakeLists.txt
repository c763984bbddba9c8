# Benchmarks of the servo library on rendered synthetic views (the test suite's ray-caster).
# Run: build/bin/servo_bench (figures in docs/servo.md).
servotree_add_bench(servo_bench
  SOURCES
    bench_flow.cpp
    bench_fit.cpp
    bench_servo_step.cpp
    bench_ranking.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/servo/support/synthetic_scene.cpp
  LIBS servotree::servo)
target_include_directories(servo_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/servo)
