// The files of an evaluation's report, written from the hand-made evaluation (records.hpp).
#include <gtest/gtest.h>

#include <sstream>

#include "records.hpp"
#include "servotree/eval/report.hpp"
#include "servotree/eval/rows.hpp"
#include "servotree/eval/summary.hpp"

namespace {

using namespace servotree;
namespace fs = std::filesystem;
using eval_test::readText;

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Report, WritesTheRowsSummaryAndPlots) {
  const fs::path dir = eval_test::scratch("report");
  const eval::EvalConfig config = eval_test::config();
  const std::vector<nlohmann::json> episodes = eval_test::episodes();
  const std::string note = eval::writeReport(dir, config, episodes);

  const std::vector<std::string> csv = linesOf(readText(dir / "steps.csv"));
  ASSERT_EQ(csv.size(), 14u);  // the header and 13 rows
  EXPECT_EQ(csv[0], "seed,variant,step,in_hand,selected_demo,selected_block,distance,scores,servo_steps,ticks,"
                    "failed_node,reason,verdict,cause,episode_inserted,blocks,tree_status,faults_fired,select_wall_s,"
                    "wall_s");
  EXPECT_EQ(csv[1], "1,a,1,cube,cube_demo,cube,reprojection,cube_demo=0.250;other_demo=inf,10,100,,,inserted,,3,3,"
                    "SUCCESS,0,0.500,2.000");
  EXPECT_EQ(csv[12], "3,a,2,prism,prism_demo,prism,reprojection,prism_demo=0.250;other_demo=inf,22,220,Insert_node,"
                     "\"dropped while carrying, at 0.31 m\",dropped,grasp_slipped,2,3,FAILURE,0,0.500,2.000");

  const std::vector<std::string> jsonl = linesOf(readText(dir / "steps.jsonl"));
  const std::vector<nlohmann::json> rows = eval::rowsOf(episodes);
  ASSERT_EQ(jsonl.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(nlohmann::json::parse(jsonl[i]), rows[i]) << i;

  const std::string summary_json = readText(dir / "summary.json");
  EXPECT_EQ(summary_json, eval::summarise(config, rows, episodes).dump(2) + "\n");

  const std::string md = readText(dir / "summary.md");
  EXPECT_EQ(md.rfind("# Evaluation summary\n\nTree `shape_sorting.xml`, scene `shape_sorting`, 3 seeds (1-3), pool "
                     "`/pools/sorting`.\n\n", 0), 0u) << md;
  EXPECT_NE(md.find("| a | 3 | 2/3 (67 %) | 21 % - 94 % | 1/3 (33 %) | 6 % - 79 % |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 2 | 1/2 (50 %) | 9 % - 91 % | 1/2 (50 %) | 9 % - 91 % |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | 7/9 (78 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | 9 | 7 | 0 | 0 | 1 | 1 | 0 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 1 | 0 | 0 | 0 | 0 | 0 | 0 | 0 |\n"), std::string::npos) << md;  // wrong_block first
  EXPECT_NE(md.find("| a | 27 (n 3) | 17 (n 3) | 10 (n 3) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 16 (n 2) | 10 (n 1) | 6 (n 1) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("Wall time: 60.0 s per episode on average (median 60.0 s), 5.0 min of episodes in all.\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| 50.00 | 0.00 | 30.00 | 0.00 | 0.00 | 0.00 | 0.00 | 20.00 |\n"), std::string::npos) << md;

  EXPECT_EQ(linesOf(readText(dir / "plots" / "success.dat")).size(), 3u);
  EXPECT_EQ(linesOf(readText(dir / "plots" / "failures.dat"))[2], "b 1 0 0 0 0 0 0 0");
  EXPECT_EQ(linesOf(readText(dir / "plots" / "servo_steps.dat"))[3], "3 10.00 6.00");
  EXPECT_TRUE(fs::exists(dir / "plots" / "plots.gp"));
  if (note.empty()) {
    for (const char* png : {"success.png", "failures.png", "servo_steps.png"}) EXPECT_TRUE(fs::exists(dir / png)) << png;
  } else {
    EXPECT_NE(note.find("gnuplot"), std::string::npos) << note;
  }
  EXPECT_FALSE(fs::exists(dir / "training.csv"));  // only with --features
}

TEST(Report, FeaturesWriteTheFollowedCandidatesDistances) {
  const fs::path dir = eval_test::scratch("report_features");
  eval::EvalConfig config = eval_test::config();
  config.features = true;
  std::vector<nlohmann::json> episodes = eval_test::episodes();
  nlohmann::json& first = episodes[0]["result"]["steps"][0];  // seed 1 of a, inserted
  first["features"] = {{{"name", "cube_demo"}, {"point_quality_m", 0.012}, {"colour_quality", 0.5}, {"reprojection", 3.25}},
                       {{"name", "other_demo"}, {"point_quality_m", 0.2}, {"colour_quality", 0.9}, {"reprojection", 40.0}}};
  nlohmann::json& failed = episodes[1]["result"]["steps"][0];  // seed 1 of b, wrong block
  failed["features"] = {{{"name", "cube_demo"}, {"point_quality_m", 0.03}, {"colour_quality", 0.25}, {"reprojection", 7.5}}};
  (void)eval::writeReport(dir, config, episodes);
  EXPECT_EQ(readText(dir / "training.csv"),
            "# servotree eval --features: one line per step, the selected demo's distances; success = step inserted\n"
            "point_quality_m,colour_quality,reprojection,success\n0.012,0.5,3.25,1\n0.03,0.25,7.5,0\n");
}

}  // namespace
