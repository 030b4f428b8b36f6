// The wave_propagator executable: --help/--version, bad case files (exit 2,
// message naming the file and the key, no partial output), and a small run
// that writes every output atomically with the one-line summary.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kProgram = std::string(HYCOAST_BINARY_DIR) + "/wave_propagator/wave_propagator";

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(HYCOAST_BINARY_DIR) / "tests/propagator/cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Result run(const fs::path& dir, const std::string& arguments) {
  const std::string command = "cd '" + dir.string() + "' && '" + kProgram + "' " + arguments +
                              " > stdout.txt 2> stderr.txt";
  const int raw = std::system(command.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "stdout.txt");
  r.err = slurp(dir / "stderr.txt");
  return r;
}

const std::string kGoodCase =
    "title = \"small flume\"\n"
    "[domain]\nlength = 20.0\ncell_size = 0.1\nlayers = 2\n"
    "[bathymetry]\npoints = [[0.0, -0.5], [20.0, -0.5]]\n"
    "[wave]\ntype = \"regular\"\nheight = 0.02\nperiod = 2.0\n"
    "[boundary]\nend = \"sponge\"\nsponge_width = 8.0\n"
    "[time]\nduration = 4.0\n"
    "[output]\ninterval = 0.1\ngauges = [2.0, 5.0]\nstatistics_file = \"statistics.csv\"\nsnapshot_interval = 1.0\n"
    "[[hybridization]]\nx = 6.0\nincident_only = false\nfile = \"boundary.nc\"\n";

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

bool has_partial(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".partial.") != std::string::npos) return true;
  }
  return false;
}

TEST(Cli, HelpAndVersion) {
  const fs::path dir = scratch("help");
  const Result help = run(dir, "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("[bathymetry]"), std::string::npos) << "the help shows an example case";
  const Result version = run(dir, "--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.out.find("wave_propagator"), std::string::npos);
}

TEST(Cli, SmallRunWritesOutputsAndSummary) {
  const fs::path dir = scratch("run");
  write(dir / "case.toml", kGoodCase);
  const Result r = run(dir, "case.toml -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("200 cells x 2 layers"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("steps/s"), std::string::npos);
  EXPECT_NE(r.out.find("sponge"), std::string::npos) << "the summary lists the active effects";
  EXPECT_TRUE(fs::exists(dir / "gauges.nc"));
  EXPECT_TRUE(fs::exists(dir / "boundary.nc"));
  EXPECT_TRUE(fs::exists(dir / "statistics.csv"));
  // ParaView snapshots at t = 0, 1, 2, 3, 4 s and their collection.
  EXPECT_TRUE(fs::exists(dir / "flume_00004.vtu"));
  const std::string collection = slurp(dir / "flume.pvd");
  std::size_t datasets = 0;
  for (auto at = collection.find("<DataSet"); at != std::string::npos; at = collection.find("<DataSet", at + 1)) ++datasets;
  EXPECT_EQ(datasets, 5u);
  EXPECT_NE(slurp(dir / "flume_00002.vtu").find("NumberOfCells=\"398\""), std::string::npos);  // 199 x 2 quads
  EXPECT_FALSE(has_partial(dir));
}

TEST(Cli, SummaryGivesTheCellsOfEachRun) {
  // An incident-only point beside gauges: the full flume runs, then the
  // incident-only domain (flat bed and sponge behind x = 6 m), each with its
  // own cell count; the summary names both, in that order.
  const fs::path dir = scratch("two_runs");
  std::string text = kGoodCase;
  text.replace(text.find("incident_only = false"), 21, "incident_only = true");
  text += "name = \"mb\"\n";
  write(dir / "case.toml", text);
  const Result r = run(dir, "case.toml -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 runs, 200 (full flume) + "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" (incident-only mb) cells x 2 layers"), std::string::npos) << r.out;
}

struct BadCase {
  const char* name;
  std::string from, to;  // replace `from` by `to` in the good case
  std::string expected;  // part of the message
};

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, ExitsTwoNamingTheKeyWithoutOutput) {
  const BadCase c = GetParam();
  const fs::path dir = scratch(c.name);
  std::string text = kGoodCase;
  const auto at = text.find(c.from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, c.from.size(), c.to);
  write(dir / "case.toml", text);
  const Result r = run(dir, "case.toml -q");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("case.toml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "gauges.nc"));
  EXPECT_FALSE(fs::exists(dir / "boundary.nc"));
  EXPECT_FALSE(has_partial(dir));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(BadCase{"unknown_key", "layers = 2", "layers = 2\nlayer_count = 3", "domain.layer_count"},
                      BadCase{"negative_cell", "cell_size = 0.1", "cell_size = -0.1", "domain.cell_size"},
                      BadCase{"bad_friction", "[time]", "[physics]\nfriction = \"rough\"\n[time]", "physics.friction"},
                      BadCase{"dry_beach", "[20.0, -0.5]]", "[20.0, 0.5]]", "wetting_drying"},
                      BadCase{"gauge_outside", "gauges = [2.0, 5.0]", "gauges = [2.0, 50.0]", "output.gauges"},
                      BadCase{"point_on_land", "x = 6.0", "x = 60.0", "hybridization"},
                      BadCase{"bad_courant", "duration = 4.0", "duration = 4.0\ncourant_max = 1.5", "time.courant_max"},
                      BadCase{"missing_bed_file", "points = [[0.0, -0.5], [20.0, -0.5]]", "file = \"nowhere.txt\"",
                              "nowhere.txt"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

// The example cases shipped with the propagator and the case-file reference
// in wave_propagator/README.md stay valid (every key known).
TEST(Cli, ExampleCasesParse) {
  std::vector<std::pair<std::string, std::string>> cases;
  for (const char* name : {"ciem_flume.toml", "beji_battjes_bar.toml"}) {
    cases.emplace_back(name, slurp(fs::path(HYCOAST_SOURCE_DIR) / "wave_propagator/examples" / name));
  }
  const std::string readme = slurp(fs::path(HYCOAST_SOURCE_DIR) / "wave_propagator/README.md");
  const std::string fence = "```toml\n";
  const auto begin = readme.find(fence), end = readme.find("```", begin + fence.size());
  ASSERT_NE(begin, std::string::npos) << "wave_propagator/README.md: no toml listing";
  ASSERT_NE(end, std::string::npos) << "wave_propagator/README.md: the toml listing is not closed";
  cases.emplace_back("README.md", readme.substr(begin + fence.size(), end - begin - fence.size()));
  for (auto& [name, text] : cases) {
    const fs::path dir = scratch("example_" + name);
    // Run the first second only: the check is that every key is accepted.
    const auto set = [&text = text](const std::string& key, const std::string& value) {
      const auto at = text.find("\n" + key + " = ");
      if (at != std::string::npos) text.replace(at + 1, text.find('\n', at + 1) - at - 1, key + " = " + value);
      return at != std::string::npos;
    };
    ASSERT_TRUE(set("duration", "1.0")) << name;
    set("statistics_start", "0.0");
    set("statistics_end", "1.0");
    write(dir / "case.toml", text);
    const Result r = run(dir, "case.toml -q");
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
  }
}

TEST(Cli, MissingCaseFileExitsTwo) {
  const fs::path dir = scratch("missing");
  const Result r = run(dir, "no_such_case.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_such_case.toml"), std::string::npos) << r.err;
}

}  // namespace
