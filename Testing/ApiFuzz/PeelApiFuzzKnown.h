// Failure signatures and the corpus's known failures for the API-sequence
// fuzzer (docs/RELIABILITY.md).
#ifndef PeelApiFuzzKnown_h
#define PeelApiFuzzKnown_h

#include <dirent.h>

#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace peelfuzz
{
// The outcome without object addresses, to compare two failures.
inline std::string Signature(const std::string& outcome)
{
  return std::regex_replace(outcome, std::regex("0x[0-9a-fA-F]+"), "0x");
}

// The "# expect: TEXT" lines of the known-*.txt files of a folder: failures
// whose signature holds TEXT are known (their fix is pending).
inline std::vector<std::pair<std::string, std::string>> ReadKnown(const std::string& folder)
{
  std::vector<std::pair<std::string, std::string>> known;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* e = readdir(dir))
    {
      const std::string name = e->d_name;
      if (name.compare(0, 6, "known-") != 0)
        continue;
      std::ifstream in(folder + "/" + name);
      std::string line;
      while (std::getline(in, line))
        if (line.compare(0, 10, "# expect: ") == 0)
          known.emplace_back(line.substr(10), name);
    }
    closedir(dir);
  }
  return known;
}

inline std::string KnownAs(
  const std::vector<std::pair<std::string, std::string>>& known, const std::string& signature)
{
  for (const auto& k : known)
    if (signature.find(k.first) != std::string::npos)
      return k.second;
  return std::string();
}

}

#endif
