// Random mutations of the shipped scenario, object and configuration files, read by the real readers:
// every outcome is a loaded value or an InputError naming the mutated file; never another exception, a
// crash or a hang (CI runs this under ASan/UBSan too). Seeded: the same cases every run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "benchmarks/harness/episode_config.h"
#include "controller/common/input_error.h"
#include "sim/scenario/scenario.h"

namespace handover {
namespace {

namespace fs = std::filesystem;
const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> texts;
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const fs::path& p : paths) texts.push_back(readFile(p));
  return texts;
}

// Text that YAML, the readers' ranges and their checks treat specially.
const std::vector<std::string> kTokens = {
    "[", "]", "{", "}", ":", ": ", ",", "- ", "#", "'", "\"", "\n", "  ", "\t", "&a ", "*a", "!!binary ", "!!str ",
    ".nan", ".inf", "-.inf", "1e400", "-1e308", "1e-320", "0x7fffffffffffffff", "18446744073709551616", "-0", "~",
    "null", "[]", "{}", "? ", "|\n", ">\n", "---\n", "...\n", "%YAML 1.2\n", std::string(1, '\0'), "\xff\xfe", "\xc3(",
    "object: banana\n", "location: left\n", "holding: top\n", "seed: 7\n", "rest_position: [0.5, 0.0, -0.2]\n",
    "approach: {start_s: 1e9}\n", "[[[[[[[[", "]]]]", "{a: {b: {c: {d: ", "<<: *a\n"};

std::string mutate(std::string text, std::mt19937& rng) {
  auto pick = [&](size_t n) { return n ? std::uniform_int_distribution<size_t>(0, n - 1)(rng) : size_t{0}; };
  auto lines = [&] {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
  };
  auto join = [](const std::vector<std::string>& ls) {
    std::string s;
    for (const std::string& l : ls) s += l + "\n";
    return s;
  };
  const int edits = 1 + static_cast<int>(pick(3));
  for (int e = 0; e < edits; ++e) {
    switch (pick(8)) {
      case 0: {  // delete a span
        const size_t at = pick(text.size() + 1), n = 1 + pick(20);
        text.erase(std::min(at, text.size()), n);
        break;
      }
      case 1:  // insert a token
        text.insert(pick(text.size() + 1), kTokens[pick(kTokens.size())]);
        break;
      case 2: {  // duplicate a line
        std::vector<std::string> ls = lines();
        if (!ls.empty()) {
          const size_t i = pick(ls.size());
          ls.insert(ls.begin() + static_cast<long>(pick(ls.size() + 1)), ls[i]);
        }
        text = join(ls);
        break;
      }
      case 3: {  // delete a line
        std::vector<std::string> ls = lines();
        if (!ls.empty()) ls.erase(ls.begin() + static_cast<long>(pick(ls.size())));
        text = join(ls);
        break;
      }
      case 4: {  // swap two lines
        std::vector<std::string> ls = lines();
        if (ls.size() > 1) std::swap(ls[pick(ls.size())], ls[pick(ls.size())]);
        text = join(ls);
        break;
      }
      case 5: {  // replace a number by a token
        std::vector<size_t> digits;
        for (size_t i = 0; i < text.size(); ++i)
          if (std::isdigit(static_cast<unsigned char>(text[i])) && (i == 0 || !std::isdigit(static_cast<unsigned char>(text[i - 1]))))
            digits.push_back(i);
        if (digits.empty()) break;
        const size_t at = digits[pick(digits.size())];
        size_t end = at;
        while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.' || text[end] == 'e')) ++end;
        text.replace(at, end - at, kTokens[pick(kTokens.size())]);
        break;
      }
      case 6:  // truncate
        text.resize(pick(text.size() + 1));
        break;
      case 7: {  // shift a line's indentation
        std::vector<std::string> ls = lines();
        if (!ls.empty()) {
          std::string& l = ls[pick(ls.size())];
          if (pick(2) && !l.empty() && l[0] == ' ') l.erase(0, 1 + pick(std::min<size_t>(l.size(), 3)));
          else l.insert(0, std::string(1 + pick(4), ' '));
        }
        text = join(ls);
        break;
      }
    }
  }
  return text;
}

struct Outcome {
  int accepted = 0, refused = 0;
};

// Mutates `originals` `cases` times and reads each with `read(text, source)`.
Outcome fuzz(const std::vector<std::string>& originals, int cases, unsigned seed,
             const std::function<void(const std::string&, const std::string&)>& read) {
  Outcome o;
  std::mt19937 rng(seed);
  for (int i = 0; i < cases; ++i) {
    const std::string source = "fuzz_case_" + std::to_string(i) + ".yaml";
    const std::string text = mutate(originals[static_cast<size_t>(i) % originals.size()], rng);
    try {
      read(text, source);
      ++o.accepted;
    } catch (const InputError& e) {
      ++o.refused;
      if (std::string(e.what()).rfind(source + ":", 0) != 0 && std::string(e.what()).rfind(kScenes, 0) != 0)
        ADD_FAILURE() << "the message does not start with the file's name: " << e.what() << "\n--- input:\n" << text;
      if (e.reason().empty()) ADD_FAILURE() << "no reason given: " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n--- input:\n" << text;
    }
  }
  return o;
}

// Enough cases to reach most readers' checks, few enough for a few seconds under ASan; more with
// HANDOVER_FUZZ_CASES=N (and another seed with HANDOVER_FUZZ_SEED) when hunting.
const int kCases = std::getenv("HANDOVER_FUZZ_CASES") ? std::atoi(std::getenv("HANDOVER_FUZZ_CASES")) : 1500;
const unsigned kSeed = std::getenv("HANDOVER_FUZZ_SEED") ? static_cast<unsigned>(std::atoi(std::getenv("HANDOVER_FUZZ_SEED"))) : 0;

TEST(InputFuzz, MutatedScenariosAreLoadedOrRefusedByName) {
  const std::vector<std::string> originals = filesIn(kScenes + "/scenarios");
  ASSERT_GE(originals.size(), 30u);
  const Outcome o = fuzz(originals, kCases, kSeed + 1, [](const std::string& text, const std::string& source) {
    const Scenario s = loadScenarioText(text, source, kScenes);
    s.checkTimesWithin(25.0);
  });
  std::printf("scenarios: %d accepted, %d refused\n", o.accepted, o.refused);
  EXPECT_GT(o.refused, kCases / 4);   // the mutations reach the checks...
  EXPECT_GT(o.accepted, kCases / 20);  // ...and leave some files valid
}

TEST(InputFuzz, MutatedObjectsAreLoadedOrRefusedByName) {
  const std::vector<std::string> originals = filesIn(kScenes + "/objects");
  ASSERT_GE(originals.size(), 13u);
  const Outcome o = fuzz(originals, kCases, kSeed + 2, [](const std::string& text, const std::string& source) {
    loadObjectSpecText(text, source);
  });
  std::printf("objects: %d accepted, %d refused\n", o.accepted, o.refused);
  EXPECT_GT(o.refused, kCases / 4);
  EXPECT_GT(o.accepted, kCases / 20);
}

TEST(InputFuzz, MutatedConfigurationsAreLoadedOrRefusedByName) {
  const std::vector<std::string> originals = {readFile(kScenes + "/config/defaults.yaml")};
  const Outcome o = fuzz(originals, kCases, kSeed + 3, [](const std::string& text, const std::string& source) {
    EpisodeConfig c;
    loadConfig(YamlReader::fromString(text, source), c);
  });
  std::printf("configurations: %d accepted, %d refused\n", o.accepted, o.refused);
  EXPECT_GT(o.refused, kCases / 4);
  EXPECT_GT(o.accepted, kCases / 20);
}

TEST(InputFuzz, AliasesCannotMultiplyAFileIntoBillionsOfValues) {
  std::string laughs = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 10; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  try {
    EpisodeConfig c;
    loadConfig(YamlReader::fromString(laughs, "laughs.yaml"), c);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("laughs.yaml: "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("more than 100000 values"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace handover
