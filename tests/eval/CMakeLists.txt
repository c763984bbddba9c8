# Unit tests of the eval library (eval/): configuration, options, statistics, rows, summary,
# report files, results folder, merge, progress and the runner (with a stand-in for
# `servotree run`). The evaluation end to end is tests/cli/test_eval.cpp.
servotree_add_test(test_eval_lib
  SOURCES test_config.cpp test_statistics.cpp test_rows_summary.cpp test_report.cpp test_folder_merge.cpp
    test_runner.cpp
  LIBS servotree::eval)
