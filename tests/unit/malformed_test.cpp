// The malformed-input corpus: tests/data/malformed/*.json (scenes) and *.svg (guides), each
// listed in expected.txt with a fragment of the one message it must give when laid out. Every file
// must be listed and every listed file must exist, so that a case cannot silently drop out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "flourish/error.hpp"
#include "flourish/project.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(FLOURISH_TEST_DATA) / "malformed";

struct Case {
  std::string file;
  std::string fragment;
};

std::vector<Case> read_expectations() {
  std::vector<Case> cases;
  std::ifstream in(kCorpus / "expected.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto tab = line.find('\t');
    if (tab == std::string::npos) {
      ADD_FAILURE() << "expected.txt: no tab in: " << line;
      continue;
    }
    cases.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

TEST(MalformedCorpus, EveryFileIsListedOnce) {
  std::vector<Case> cases = read_expectations();
  std::set<std::string> listed;
  for (const Case& c : cases) {
    EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
    EXPECT_TRUE(fs::exists(kCorpus / c.file)) << "listed but missing: " << c.file;
  }
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".json" && ext != ".svg") continue;
    ++files;
    EXPECT_TRUE(listed.count(entry.path().filename().string())) << "not listed: " << entry.path();
  }
  EXPECT_GE(files, 30u);
}

// Names the case by its file in gtest's messages.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, GivesItsOneMessage) {
  const Case& c = GetParam();
  fs::path path = kCorpus / c.file;
  try {
    lay_out_input(path, {});
    FAIL() << c.file << " laid out without an error";
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_EQ(e.file(), path.string());
    // The message names the file, then the place, then the reason, on one line.
    const std::string expected = path.string() + ": ";
    EXPECT_EQ(what.rfind(expected, 0), 0u) << what;
    EXPECT_NE(what.find(c.fragment), std::string::npos)
        << "  got: " << what << "\n want: " << c.fragment;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = fs::path(info.param.file).stem().string();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(read_expectations()), case_name);

}  // namespace
}  // namespace flourish
