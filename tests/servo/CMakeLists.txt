# Unit tests of the servo library, on synthetic data (rendered RGB-D views, toy problems).
# Test suites are named Servo*, so `ctest -R Servo` selects them.
find_package(nlohmann_json 3 REQUIRED)
servotree_add_test(servo_tests
  SOURCES
    support/temp_dir.cpp
    support/synthetic_scene.cpp
    test_demo_store.cpp
    test_demo_set.cpp
    test_flow.cpp
    test_geometry.cpp
    test_rigid_fit.cpp
    test_servo_controller.cpp
    test_colour_balance.cpp
    test_keyframes.cpp
    test_sequence_tracker.cpp
    test_selection.cpp
    test_mlp.cpp
    test_table_clusters.cpp
    test_fit_verification.cpp
    test_footprint.cpp
  LIBS servotree::servo nlohmann_json::nlohmann_json)
target_include_directories(servo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
