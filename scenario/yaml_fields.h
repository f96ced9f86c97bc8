#pragma once
// Typed reading of a YAML document for the scenario loader, with every error naming
// file:line:column, the dotted key path, what is wrong and what was expected.
//
// The readers throw YamlError; the loader catches it once at its public boundary and turns it
// into a Result, so that dozens of nested reads need no error plumbing.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"

namespace defvol::yaml {

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A node with its dotted path ("obstacles[2].box.size") and the file it came from.
class Field {
 public:
  Field(YAML::Node node, std::string path, const std::string* file, YAML::Mark parent_mark);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  SourceLocation where() const;
  /// Another node of the same file (a value or key under this one).
  Field child(const YAML::Node& node, std::string path) const;

  /// "file:line:col: path: problem" (+ "; expected ..." when given), thrown as YamlError.
  [[noreturn]] void fail(const std::string& problem, const std::string& expected = "") const;

  double number() const;  ///< a finite number
  /// A number in [lo, hi]; open ends exclude the bound.
  double number(double lo, double hi, bool lo_open = false, bool hi_open = false) const;
  long long integer(long long lo, long long hi) const;
  /// A seed, by the one rule (planning/configuration.h: kSeedRule).
  std::uint64_t seed() const;
  bool boolean() const;
  std::string string() const;  ///< a non-empty scalar
  /// One of the given words.
  std::string word(std::initializer_list<const char*> choices) const;
  /// A sequence of exactly n finite numbers.
  std::vector<double> numbers(size_t n) const;
  Eigen::Vector3d vec3() const;
  /// [lo, hi] with lo ≤ hi.
  std::pair<double, double> range() const;
  /// The sequence's items.
  std::vector<Field> items() const;

 private:
  YAML::Node node_;
  std::string path_;
  const std::string* file_;
  YAML::Mark parent_mark_;  ///< for a missing node: where it should have been
};

/// A mapping whose keys must come from a fixed list: unknown keys (with the nearest valid one
/// suggested), duplicate keys and a non-mapping are errors at construction.
class Fields {
 public:
  Fields(const Field& map, std::initializer_list<const char*> keys);

  bool has(const char* key) const;
  /// The value; a missing key is an error naming the mapping.
  Field get(const char* key) const;
  /// The value, or a null field (use has() first) — for optional keys.
  Field optional(const char* key) const;
  const Field& self() const { return map_; }
  /// Exactly one of the keys is present (e.g. size or spacing); returns it.
  const char* oneOf(std::initializer_list<const char*> keys) const;
  /// None of the keys is present (keys for the other kind of scenario); names why.
  void forbid(std::initializer_list<const char*> keys, const std::string& why) const;

 private:
  Field map_;
  std::vector<std::string> keys_;
};

/// The root of a parsed document (a YAML syntax error is a YamlError with its location).
Field parseYaml(const std::string& text, const std::string* file);

/// The nearest of the candidates to word by edit distance, or "" when none is close.
std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace defvol::yaml
