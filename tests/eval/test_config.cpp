// The evaluation's configuration: its JSON form and the errors of a broken one, the options
// that make it (seeds, variants, shard, settings) and the episodes of a shard.
#include <gtest/gtest.h>

#include <fstream>

#include "records.hpp"
#include "servotree/eval/config.hpp"
#include "servotree/eval/config_options.hpp"
#include "servotree/eval/tree_hash.hpp"

namespace {

using namespace servotree;
using eval::EvalConfig;

EvalConfig everyField() {
  EvalConfig c = eval_test::config();
  c.tree_id = "Sorting";
  c.fault = "drop:p=0.2";
  c.flow = "farneback";
  c.depth_noise = "d435";
  c.colour_balance = "grey_world";
  c.vary = {"light:0.5", "recolour"};
  c.features = true;
  c.shard = {2, 3};
  return c;
}

std::string fromJsonError(const nlohmann::json& j) {
  try {
    (void)EvalConfig::fromJson(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Config, RoundTripsThroughJson) {
  const EvalConfig c = everyField();
  const nlohmann::json j = c.toJson();
  EXPECT_EQ(j["format"], "servotree-eval 1");
  const EvalConfig back = EvalConfig::fromJson(nlohmann::json::parse(j.dump(2)));
  EXPECT_EQ(back.toJson(), j);
  EXPECT_EQ(back.tree_id, "Sorting");
  EXPECT_EQ(back.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(back.variants.size(), 2u);
  EXPECT_EQ(back.variants[1].name, "b");
  EXPECT_EQ(back.variants[1].sets, std::vector<std::string>{"distance=random"});
  EXPECT_EQ(back.vary, (std::vector<std::string>{"light:0.5", "recolour"}));
  EXPECT_TRUE(back.features);
  EXPECT_EQ(back.shard.index, 2);
  EXPECT_EQ(back.shard.count, 3);
  EXPECT_TRUE(eval::differences(c, back, true).empty());
}

TEST(Config, OlderConfigurationsGetTheDefaultsOfTheNewerFields) {
  nlohmann::json j = everyField().toJson();
  for (const char* field : {"features", "depth_noise", "colour_balance", "vary"}) j.erase(field);
  const EvalConfig c = EvalConfig::fromJson(j);
  EXPECT_FALSE(c.features);
  EXPECT_EQ(c.depth_noise, "off");
  EXPECT_EQ(c.colour_balance, "off");
  EXPECT_TRUE(c.vary.empty());
}

TEST(Config, AMissingFieldIsNamed) {
  for (const char* field : {"tree", "tree_hash", "seeds", "demos", "variants", "fault", "flow", "shard"}) {
    nlohmann::json j = everyField().toJson();
    j.erase(field);
    const std::string error = fromJsonError(j);
    EXPECT_NE(error.find("not an evaluation configuration"), std::string::npos) << error;
    EXPECT_NE(error.find(std::string("'") + field + "'"), std::string::npos) << field << ": " << error;
  }
  nlohmann::json j = everyField().toJson();
  j["variants"][0].erase("sets");
  EXPECT_NE(fromJsonError(j).find("'sets'"), std::string::npos) << fromJsonError(j);
  j = everyField().toJson();
  j["shard"].erase("count");
  EXPECT_NE(fromJsonError(j).find("'count'"), std::string::npos) << fromJsonError(j);
}

TEST(Config, AnotherFormatOrAWrongTypeIsRefusedNamingTheField) {
  nlohmann::json j = everyField().toJson();
  j["format"] = "servotree-eval 2";
  EXPECT_NE(fromJsonError(j).find("format is not 'servotree-eval 1'"), std::string::npos) << fromJsonError(j);
  j = everyField().toJson();
  j["seeds"] = "1-3";
  EXPECT_NE(fromJsonError(j).find("not an evaluation configuration"), std::string::npos) << fromJsonError(j);
  EXPECT_NE(fromJsonError(j).find("field 'seeds'"), std::string::npos) << fromJsonError(j);
  j = everyField().toJson();
  j["shard"]["index"] = "first";
  EXPECT_NE(fromJsonError(j).find("field 'index'"), std::string::npos) << fromJsonError(j);
  j = everyField().toJson();
  j["features"] = "yes";
  EXPECT_NE(fromJsonError(j).find("field 'features'"), std::string::npos) << fromJsonError(j);
  EXPECT_NE(fromJsonError(nlohmann::json::array()).find("not an evaluation configuration"), std::string::npos);
}

TEST(Config, DifferencesNameTheFieldsAndTheShardOnlyWhenAsked) {
  const EvalConfig a = everyField();
  EvalConfig b = a;
  b.seeds.push_back(4);
  b.tree_hash = "changed";
  b.shard = {1, 3};
  EXPECT_EQ(eval::differences(a, b, false), (std::vector<std::string>{"seeds", "tree_hash (the tree file changed)"}));
  EXPECT_EQ(eval::differences(a, b, true),
            (std::vector<std::string>{"seeds", "shard", "tree_hash (the tree file changed)"}));
}

TEST(Config, ShardsTakeEveryNthEpisodeSeedMajor) {
  EvalConfig c = eval_test::config();  // seeds 1-3, variants a and b
  using Episodes = std::vector<std::pair<std::uint64_t, int>>;
  EXPECT_EQ(c.allEpisodes(), (Episodes{{1, 0}, {1, 1}, {2, 0}, {2, 1}, {3, 0}, {3, 1}}));
  EXPECT_EQ(c.shardEpisodes(), c.allEpisodes());
  c.shard = {1, 4};
  EXPECT_EQ(c.shardEpisodes(), (Episodes{{1, 0}, {3, 0}}));
  c.shard = {2, 4};
  EXPECT_EQ(c.shardEpisodes(), (Episodes{{1, 1}, {3, 1}}));
  c.shard = {4, 4};
  EXPECT_EQ(c.shardEpisodes(), (Episodes{{2, 1}}));
  c.shard = {6, 6};
  EXPECT_EQ(c.shardEpisodes(), (Episodes{{3, 1}}));
  c.shard = {7, 7};
  EXPECT_TRUE(c.shardEpisodes().empty());
}

TEST(ConfigOptions, SeedsAreUtilsListWithTheOptionInFront) {
  std::vector<std::uint64_t> seeds;
  std::string error;
  ASSERT_TRUE(eval::parseSeeds("1000-1002,7,1001", seeds, error)) << error;
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{1000, 1001, 1002, 7}));
  EXPECT_FALSE(eval::parseSeeds("9-3", seeds, error));
  EXPECT_EQ(error.rfind("--seeds '9-3': ", 0), 0u) << error;
  EXPECT_NE(error.find("9-3", 15), std::string::npos) << error;
  EXPECT_FALSE(eval::parseSeeds("three", seeds, error));
  EXPECT_EQ(error.rfind("--seeds 'three': ", 0), 0u) << error;
}

TEST(ConfigOptions, VariantErrorsNameTheVariant) {
  eval::Variant v;
  std::string error;
  ASSERT_TRUE(eval::parseVariant("rep:distance=reprojection,max_score=2", v, error)) << error;
  EXPECT_EQ(v.name, "rep");
  EXPECT_EQ(v.sets, (std::vector<std::string>{"distance=reprojection", "max_score=2"}));
  ASSERT_TRUE(eval::parseVariant("plain", v, error)) << error;
  EXPECT_EQ(v.name, "plain");
  EXPECT_TRUE(v.sets.empty());
  EXPECT_FALSE(eval::parseVariant("no good:distance=random", v, error));
  EXPECT_EQ(error, "--variant 'no good:distance=random': the name before ':' must be letters, digits and _.+- only");
  EXPECT_FALSE(eval::parseVariant(":distance=random", v, error));
  EXPECT_FALSE(eval::parseVariant("rnd:distance", v, error));
  EXPECT_EQ(error, "--variant 'rnd:distance': 'distance' is not key=value");

  std::vector<eval::Variant> variants;
  ASSERT_TRUE(eval::parseVariants({}, variants, error));
  ASSERT_EQ(variants.size(), 1u);
  EXPECT_EQ(variants[0].name, "default");
  EXPECT_FALSE(eval::parseVariants({"a:distance=random", "b", "a:distance=reprojection"}, variants, error));
  EXPECT_EQ(error, "--variant a: given twice");
}

TEST(ConfigOptions, ShardErrorsNameTheText) {
  eval::Shard shard;
  std::string error;
  ASSERT_TRUE(eval::parseShard("3/4", shard, error)) << error;
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 4);
  for (const char* bad : {"3/2", "0/4", "1/0", "4", "a/b", "1/", "/4", "-1/4", "1/100001", "1/4/5"}) {
    EXPECT_FALSE(eval::parseShard(bad, shard, error)) << bad;
    EXPECT_EQ(error, std::string("--shard '") + bad + "': expected I/N with 1 <= I <= N (e.g. 1/4)");
  }
}

TEST(ConfigOptions, ASettingMustBeAKeyTheTreeReads) {
  EvalConfig c = eval_test::config();  // --set weights=..., variants set distance
  EXPECT_EQ(eval::unknownSetting(c, {"distance", "weights"}), "");
  EXPECT_EQ(eval::unknownSetting(c, {"distance", "max_score"}),
            "--set 'weights=w.mlp': no port of shape_sorting.xml reads the key 'weights' (keys the tree reads: "
            "distance, max_score)");
  c.sets = {"weights"};
  EXPECT_EQ(eval::unknownSetting(c, {"distance", "weights"}), "--set 'weights': expected key=value");
  c.sets.clear();
  c.variants[1].sets = {"distnce=random"};
  EXPECT_EQ(eval::unknownSetting(c, {"distance"}),
            "--variant b 'distnce=random': no port of shape_sorting.xml reads the key 'distnce' (keys the tree "
            "reads: distance)");
}

TEST(ConfigOptions, OptionsAreCheckedInOrderAndMadeAbsolute) {
  const auto dir = eval_test::scratch("options");
  std::ofstream(dir / "tree.xml") << "<root/>";
  std::filesystem::create_directories(dir / "pool");
  std::filesystem::create_directories(dir / "sub");
  eval::EvalOptions o{(dir / "tree.xml").string(), "1-3", (dir / "sub" / ".." / "pool").string(), "out", "2", "1/2", {}};
  EvalConfig c;
  c.scene = "shape_sorting";
  int jobs = 0;
  std::string error;
  ASSERT_TRUE(eval::readOptions(o, c, jobs, error)) << error;
  EXPECT_EQ(c.tree, (dir / "tree.xml").string());
  EXPECT_EQ(c.tree_hash, eval::hashTreeFiles(c.tree));
  EXPECT_EQ(c.demos, (dir / "pool").string());
  EXPECT_EQ(c.seeds.size(), 3u);
  EXPECT_EQ(jobs, 2);
  EXPECT_EQ(c.shard.index, 1);
  EXPECT_EQ(c.shard.count, 2);

  auto errorOf = [&](eval::EvalOptions bad, const std::string& scene = "shape_sorting") {
    EvalConfig config;
    config.scene = scene;
    EXPECT_FALSE(eval::readOptions(bad, config, jobs, error));
    return error;
  };
  EXPECT_EQ(errorOf(o, ""), "--tree, --scene, --seeds, --demos and --out are all needed (servotree eval --help)");
  eval::EvalOptions bad = o;
  bad.tree = "/nonexistent/tree.xml";
  bad.seeds = "9-3";  // the tree is checked first
  EXPECT_EQ(errorOf(bad), "--tree /nonexistent/tree.xml: no such file");
  bad = o;
  bad.seeds = "9-3";
  bad.jobs = "0";
  EXPECT_EQ(errorOf(bad).rfind("--seeds '9-3': ", 0), 0u);
  bad = o;
  bad.demos = "/nonexistent/pool";
  EXPECT_NE(errorOf(bad).find("--demos /nonexistent/pool: no such folder"), std::string::npos);
  for (const char* jobs_text : {"0", "65", "2x", "", "two"}) {
    bad = o;
    bad.jobs = jobs_text;
    EXPECT_EQ(errorOf(bad), std::string("-j '") + jobs_text + "': a number of workers from 1 to 64");
  }
  bad = o;
  bad.shard = "3/2";
  EXPECT_EQ(errorOf(bad), "--shard '3/2': expected I/N with 1 <= I <= N (e.g. 1/4)");
}

TEST(TreeHash, ChangesWithTheTreeAndTheFilesItIncludes) {
  const auto dir = eval_test::scratch("tree_hash");
  std::ofstream(dir / "main.xml") << "<root><include path=\"part.xml\"/></root>";
  std::ofstream(dir / "part.xml") << "<root>one</root>";
  const std::string before = eval::hashTreeFiles((dir / "main.xml").string());
  EXPECT_EQ(before, eval::hashTreeFiles((dir / "main.xml").string()));
  EXPECT_EQ(before.find_first_not_of("0123456789abcdef"), std::string::npos) << before;
  std::ofstream(dir / "part.xml") << "<root>two</root>";
  const std::string after = eval::hashTreeFiles((dir / "main.xml").string());
  EXPECT_NE(before, after);
  std::ofstream(dir / "main.xml") << "<root><include path=\"part.xml\"/> </root>";
  EXPECT_NE(after, eval::hashTreeFiles((dir / "main.xml").string()));
}

}  // namespace
