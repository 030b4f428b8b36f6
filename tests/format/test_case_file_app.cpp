// Strict TOML case files (case_file.hpp) and the exit statuses of run_app
// (app.hpp): the contract every hycoast executable shares.
#include <gtest/gtest.h>

#include "hycoast/app.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"

using namespace hycoast;

namespace {
// The InputError message of `f`, or "" if it did not throw one.
template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CaseFile, ReadsTypedValuesAndResolvesPaths) {
  const auto file = CaseFile::from_string(
      "title = \"flume\"\n[waves]\nheight = 0.1\nperiod = 2\nkind = \"regular\"\nspectrum = [1.0, 2, 3.5]\n"
      "[bed]\nprofile = [[0, -0.7], [10, -0.7], [20, 0.3]]\n[[gauge]]\nx = 1.0\n[[gauge]]\nx = 2.0\n",
      "/cases/flume/case.toml");
  const CaseTable root = file->root();
  EXPECT_EQ(root.required_string("title"), "flume");
  const CaseTable waves = root.table("waves");
  EXPECT_DOUBLE_EQ(waves.required_number("height", Range::positive()), 0.1);
  EXPECT_DOUBLE_EQ(waves.required_number("period", Range::positive()), 2.0);  // integer accepted as a number
  EXPECT_EQ(waves.choice("kind", "regular", {"regular", "irregular"}), "regular");
  EXPECT_EQ(waves.numbers("spectrum"), (std::vector<double>{1.0, 2.0, 3.5}));
  EXPECT_EQ(waves.integer("seed", 7, 0, 100), 7);  // absent: the default
  const auto profile = root.table("bed").pairs("profile");
  ASSERT_EQ(profile.size(), 3u);
  EXPECT_DOUBLE_EQ(profile[2][1], 0.3);
  const auto gauges = root.tables("gauge");
  ASSERT_EQ(gauges.size(), 2u);
  EXPECT_DOUBLE_EQ(gauges[0].required_number("x"), 1.0);
  EXPECT_DOUBLE_EQ(gauges[1].required_number("x"), 2.0);
  EXPECT_EQ(gauges[1].path("x"), "gauge[1].x");
  EXPECT_NO_THROW(file->finish());  // every key was read
  EXPECT_EQ(file->resolve("in.nc"), "/cases/flume/in.nc");
  EXPECT_EQ(file->resolve("/abs/in.nc"), "/abs/in.nc");
}

TEST(CaseFile, UnknownKeyIsRejectedWithItsDottedName) {
  const auto file = CaseFile::from_string("[physics]\nfriction = 0.01\nfrcition_law = \"manning\"\n", "case.toml");
  file->root().table("physics").number("friction", 0.0);
  const std::string message = input_error_of([&] { file->finish(); });
  EXPECT_NE(message.find("case.toml: physics.frcition_law: unknown key"), std::string::npos) << message;
}

TEST(CaseFile, UnknownKeyInsideAnArrayOfTables) {
  const auto file = CaseFile::from_string("[[gauge]]\nx = 1.0\n[[gauge]]\nx = 2.0\nzz = 1\n", "case.toml");
  for (const auto& g : file->root().tables("gauge")) g.required_number("x");
  const std::string message = input_error_of([&] { file->finish(); });
  EXPECT_NE(message.find("gauge[1].zz"), std::string::npos) << message;
}

TEST(CaseFile, OutOfRangeValueNamesKeyAndRange) {
  const auto file = CaseFile::from_string("[waves]\nheight = -0.1\nlayers = 200\n", "case.toml");
  const CaseTable waves = file->root().table("waves");
  std::string message = input_error_of([&] { waves.required_number("height", Range::positive()); });
  EXPECT_NE(message.find("case.toml: waves.height: expected a number > 0, got -0.1"), std::string::npos) << message;
  message = input_error_of([&] { waves.integer("layers", 2, 1, 100); });
  EXPECT_NE(message.find("waves.layers: expected an integer in [1, 100], got 200"), std::string::npos) << message;
  message = input_error_of([&] { waves.required_number("period", Range::positive()); });
  EXPECT_NE(message.find("waves.period: missing"), std::string::npos) << message;
}

TEST(CaseFile, WrongTypeAndWrongChoice) {
  const auto file = CaseFile::from_string("height = \"big\"\nkind = \"stokes9\"\n", "case.toml");
  std::string message = input_error_of([&] { file->root().number("height", 0.0); });
  EXPECT_NE(message.find("height: expected a number, got a string"), std::string::npos) << message;
  message = input_error_of([&] { file->root().choice("kind", "regular", {"regular", "stokes2"}); });
  EXPECT_NE(message.find("kind: expected one of \"regular\", \"stokes2\", got \"stokes9\""), std::string::npos)
      << message;
}

TEST(CaseFile, SyntaxErrorGivesTheLine) {
  const std::string message =
      input_error_of([] { CaseFile::from_string("[waves]\nheight = 0.1\nperiod = = 2\n", "case.toml"); });
  EXPECT_NE(message.find("case.toml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("TOML syntax error"), std::string::npos) << message;
}

TEST(CaseFile, MissingFileIsAnInputError) {
  const std::string message = input_error_of([] { CaseFile::load("/nonexistent/case.toml"); });
  EXPECT_NE(message.find("/nonexistent/case.toml: cannot open the case file"), std::string::npos) << message;
}

// ---------------------------------------------------------------------------
namespace {
int run_with(std::vector<std::string> args, const std::function<int()>& body) {
  CLI::App app{"test program", "test_program"};
  std::string option;
  app.add_option("--case", option, "case file");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return run_app(app, static_cast<int>(argv.size()), argv.data(), body);
}
}  // namespace

TEST(RunApp, ExitStatuses) {
  auto ok = [] { return kExitSuccess; };
  EXPECT_EQ(run_with({"prog"}, ok), kExitSuccess);
  EXPECT_EQ(run_with({"prog", "--help"}, ok), kExitSuccess);
  EXPECT_EQ(run_with({"prog", "--version"}, ok), kExitSuccess);
  EXPECT_EQ(run_with({"prog", "--no-such-option"}, ok), kExitBadInput);
  EXPECT_EQ(run_with({"prog", "--case"}, ok), kExitBadInput);  // option without its value
  EXPECT_EQ(run_with({"prog"}, [] () -> int { throw InputError("case.toml: waves.height: expected > 0"); }),
            kExitBadInput);
  EXPECT_EQ(run_with({"prog"}, [] () -> int { throw NumericalError("NaN at step 12"); }), kExitNumericalFailure);
  EXPECT_EQ(run_with({"prog"}, [] () -> int { throw std::runtime_error("disk full"); }), kExitRuntimeFailure);
  EXPECT_EQ(run_with({"prog"}, [] { return 5; }), 5);  // the body's own status passes through
}

TEST(RunApp, VersionStringNamesProgramAndRevision) {
  const std::string v = version_string("boundary_info");
  EXPECT_EQ(v.rfind("boundary_info ", 0), 0u) << v;
  EXPECT_NE(v.find("(git "), std::string::npos) << v;
}
