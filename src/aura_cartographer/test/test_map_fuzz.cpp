// Property-based fuzzing of the map and world loaders: seeded mutations of valid files (bytes
// flipped, lines dropped or repeated, numbers replaced by NaN, huge or negative values, brackets
// cut) must each either load to a map that passes its own validation again, or be refused with
// MapError whose every problem names the file. Nothing else may happen: no crash, no other
// exception, no half-loaded map. The iteration count is fixed, so the run is the same every time.
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/meadow_check.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>

using namespace aura::ltm;

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::string unlines(const std::vector<std::string>& ls) {
  std::string out;
  for (const auto& l : ls) out += l + "\n";
  return out;
}

std::string mutate(const std::string& text, std::mt19937& rng) {
  static const char* kTokens[] = {".nan", ".inf", "-.inf", "1e308", "-1e308", "-5", "0", "abc", "[", "]", "{",
                                  "}", ",", ":", "- ", "null", "~", "\"", "'", "#", "&a", "*a", "!!str", "\t",
                                  "1e-300", "999999999999999999999"};
  std::string s = text;
  std::uniform_int_distribution<int> kind(0, 6);
  const int k = kind(rng);
  if (s.empty()) return s;
  std::uniform_int_distribution<size_t> pos(0, s.size() - 1);
  switch (k) {
    case 0: {  // flip a byte to a random printable character
      s[pos(rng)] = static_cast<char>(std::uniform_int_distribution<int>(32, 126)(rng));
      break;
    }
    case 1: {  // insert a token
      const auto& t = kTokens[std::uniform_int_distribution<size_t>(0, std::size(kTokens) - 1)(rng)];
      s.insert(pos(rng), t);
      break;
    }
    case 2: {  // drop a line
      auto ls = lines(s);
      if (!ls.empty()) ls.erase(ls.begin() + std::uniform_int_distribution<size_t>(0, ls.size() - 1)(rng));
      s = unlines(ls);
      break;
    }
    case 3: {  // repeat a line
      auto ls = lines(s);
      if (!ls.empty()) {
        const size_t i = std::uniform_int_distribution<size_t>(0, ls.size() - 1)(rng);
        ls.insert(ls.begin() + i, ls[i]);
      }
      s = unlines(ls);
      break;
    }
    case 4: {  // replace a number by a hostile one
      std::vector<size_t> starts;
      for (size_t i = 0; i < s.size(); ++i)
        if (std::isdigit(static_cast<unsigned char>(s[i])) && (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
          starts.push_back(i);
      if (starts.empty()) break;
      const size_t i = starts[std::uniform_int_distribution<size_t>(0, starts.size() - 1)(rng)];
      size_t j = i;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
      const auto& t = kTokens[std::uniform_int_distribution<size_t>(0, 6)(rng)];
      s.replace(i, j - i, t);
      break;
    }
    case 5: {  // truncate
      s.resize(pos(rng));
      break;
    }
    default: {  // nudge a number slightly (geometry near-degeneracies)
      const size_t i = s.find_first_of("0123456789", pos(rng));
      if (i != std::string::npos) s.insert(i + 1, ".000000001");
      break;
    }
  }
  return s;
}

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  const std::string dir = std::string(AURA_ROOT) + "/maps";
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.push_back(readAll(dir + "/" + n));
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(MapFuzz, MutatedMapsAreLoadedOrRefusedCleanly) {
  const auto corpus = seeds();
  ASSERT_FALSE(corpus.empty());
  std::mt19937 rng(20261212);
  const int kIterations = 3000;
  int accepted = 0, refused = 0, built = 0, unbuildable = 0;
  for (int it = 0; it < kIterations; ++it) {
    std::string text = corpus[it % corpus.size()];
    const int rounds = 1 + it % 4;
    for (int r = 0; r < rounds; ++r) text = mutate(text, rng);
    const std::string name = "fuzz_" + std::to_string(it) + ".yaml";
    try {
      const MapFile m = parseMap(text, name);
      ++accepted;
      // What was accepted is whole and valid: writing it and loading it again must succeed.
      std::stringstream ss;
      writeMap(m, ss);
      EXPECT_NO_THROW(parseMap(ss.str(), name + " (rewritten)")) << "iteration " << it << "\n" << text;
      EXPECT_GE(m.border.size(), 3u);
      // And its meadow map is built whole and valid, or refused with the map's name: a mutated
      // but valid map (odd sizes, margins, overlapping regions cut apart) never half-builds.
      try {
        const MeadowMapData md = buildMeadowMap(m);
        const auto problems = checkMeadowMap(m, md);
        EXPECT_TRUE(problems.empty()) << "iteration " << it << ": " << (problems.empty() ? "" : problems.front()) << "\n"
                                      << text;
        ++built;
      } catch (const BuildError& e) {
        ++unbuildable;
        EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << e.what();
      }
    } catch (const MapError& e) {
      ++refused;
      ASSERT_FALSE(e.problems().empty()) << "iteration " << it;
      for (const auto& p : e.problems()) ASSERT_EQ(p.rfind(name, 0), 0u) << p;
    } catch (const std::exception& e) {
      FAIL() << "iteration " << it << ": unexpected exception " << e.what() << "\n" << text;
    }
  }
  // Both outcomes must really occur, or the mutations are not exercising the loader.
  EXPECT_GT(accepted, kIterations / 20);
  EXPECT_GT(refused, kIterations / 4);
  std::cout << "fuzz: " << accepted << " accepted (" << built << " meadow maps built, " << unbuildable
            << " refused by the builder), " << refused << " refused\n";
  EXPECT_GT(built, accepted / 2);
}

TEST(MapFuzz, RandomBytesAreRefusedCleanly) {
  std::mt19937 rng(7);
  for (int it = 0; it < 500; ++it) {
    std::string text(std::uniform_int_distribution<size_t>(0, 400)(rng), ' ');
    for (char& c : text) c = static_cast<char>(std::uniform_int_distribution<int>(1, 255)(rng));
    try {
      parseMap(text, "bytes.yaml");
      ADD_FAILURE() << "random bytes accepted as a map";
    } catch (const MapError& e) {
      ASSERT_FALSE(e.problems().empty());
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what();
    }
  }
}
