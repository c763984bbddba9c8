servotree_add_test(test_util
  SOURCES test_seed_list.cpp test_atomic_write.cpp test_child_processes.cpp test_progress_line.cpp test_json_text.cpp
    test_seed_mix.cpp test_utf8.cpp
  LIBS servotree::util)
