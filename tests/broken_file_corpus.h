#pragma once
// The broken-file corpora (tests/data/bad_scenarios, bad_sweeps): each file's first line is
// "# expect: LINE:COL: text", and reading it must fail with one line that starts at
// FILE:LINE:COL and contains the text.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace defvol::test {

/// Reads a file; its error message, or "" when it was accepted.
using CorpusReader = std::function<std::string(const std::string& path)>;

/// Checks every *.yaml of the folder against its expect line; returns how many there were.
inline size_t expectCorpusMessages(const std::filesystem::path& dir, const CorpusReader& read) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& file : files) {
    std::ifstream in(file);
    std::string header;
    std::getline(in, header);
    const std::string tag = "# expect: ";
    EXPECT_EQ(header.rfind(tag, 0), 0u) << file;
    const std::string expect = header.substr(std::min(tag.size(), header.size()));
    const size_t split = expect.find(": ");
    EXPECT_NE(split, std::string::npos) << file;
    if (split == std::string::npos)
      continue;
    const std::string location = file.string() + ":" + expect.substr(0, split) + ": ";
    const std::string text = expect.substr(split + 2);
    const std::string msg = read(file.string());
    EXPECT_FALSE(msg.empty()) << file << " was accepted";
    EXPECT_EQ(msg.rfind(location, 0), 0u)
        << file << "\n  got: " << msg << "\n  want at " << location;
    EXPECT_NE(msg.find(text), std::string::npos) << file << "\n  got: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
  return files.size();
}

}  // namespace defvol::test
