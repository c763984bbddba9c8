// The variations on the command line: --vary on run, record and sim snapshot, and variation
// scene files, as a user would give them; bad input is exit status 2 naming what and where.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using servotree::test::CliRun;
using servotree::test::runCli;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_variations_cli_tmp" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

fs::path sceneFile(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p;
}

std::string tree() { return std::string(SERVOTREE_SOURCE_DIR) + "/trees/shape_sorting.xml"; }

}  // namespace

TEST(VariationsCli, BadVariationsAreExitStatusTwoNamingWhatAndWhere) {
  CliRun r = runCli("run '" + tree() + "' --sim shape_sorting --vary recolor:0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--vary 'recolor:0.5': unknown variation 'recolor' (did you mean 'recolour'?)"),
            std::string::npos)
      << r.output;
  r = runCli("run '" + tree() + "' --sim shape_sorting --vary light:1.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("the strength must be a number in [0, 1], got '1.5'"), std::string::npos) << r.output;
  r = runCli("run '" + tree() + "' --vary light:0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("need --sim SCENE"), std::string::npos) << r.output;

  const fs::path misspelt =
      sceneFile("misspelt.json", R"({"base": "shape_sorting", "variations": {"texture": {"strenght": 0.5}}})");
  r = runCli("run '" + tree() + "' --sim '" + misspelt.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(misspelt.string() + ": variations.texture.strenght: unknown field (did you mean 'strength'?)"),
            std::string::npos)
      << r.output;
  r = runCli("sim snapshot --scene '" + misspelt.string() + "' --out x.png");
  EXPECT_EQ(r.status, 2);
  r = runCli("sim snapshot --vary same_colour:0.5 --out x.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("same_colour has no strength"), std::string::npos) << r.output;
  r = runCli("record --object square --vary blurr --out '" + scratch("demo").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("(did you mean 'blur'?)"), std::string::npos) << r.output;
  // A pool is recorded in the nominal scene only.
  const fs::path varied = sceneFile("varied.json", R"({"base": "shape_sorting", "variations": {"blur": {}}})");
  r = runCli("record --scene '" + varied.string() + "' --seeds 0-1 --objects all --out '" + scratch("pool").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("a pool is recorded in the nominal scene"), std::string::npos) << r.output;
}

TEST(VariationsCli, SnapshotShowsTheVariedViewBesideTheNominalOne) {
  const fs::path out = scratch("recolour.png");
  const CliRun r = runCli("sim snapshot --seed 1000 --wrist --vary recolour:1 --beside-nominal --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(516x256"), std::string::npos) << r.output;
  // The same from a variation scene file (its base found beside it or as a shipped name).
  const fs::path scene = sceneFile("recolour.json", R"({"base": "shape_sorting", "variations": {"recolour": {}}})");
  const fs::path out2 = scratch("recolour_file.png");
  const CliRun r2 = runCli("sim snapshot --seed 1000 --wrist --scene '" + scene.string() + "' --beside-nominal --out '" +
                           out2.string() + "'");
  ASSERT_EQ(r2.status, 0) << r2.output;
  std::ifstream a(out, std::ios::binary), b(out2, std::ios::binary);
  const std::string pa((std::istreambuf_iterator<char>(a)), {}), pb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(pa, pb);
}
