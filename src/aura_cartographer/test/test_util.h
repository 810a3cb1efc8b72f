// Helpers shared by the cartographer's gtests.
#pragma once

#include <dirent.h>

#include <algorithm>
#include <string>
#include <vector>

namespace aura {
namespace test {

// The .yaml files of a directory, sorted.
inline std::vector<std::string> yamlFiles(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace test
}  // namespace aura
