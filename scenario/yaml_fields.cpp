#include "scenario/yaml_fields.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/result.h"
#include "planning/configuration.h"

namespace defvol::yaml {

namespace {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull())
    return "nothing";
  if (node.IsMap())
    return "a mapping";
  if (node.IsSequence())
    return "a list of " + std::to_string(node.size());
  return "'" + node.Scalar() + "'";
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words)
    out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = editDistance(word, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

Field::Field(YAML::Node node, std::string path, const std::string* file, YAML::Mark parent_mark)
    : node_(std::move(node)), path_(std::move(path)), file_(file), parent_mark_(parent_mark) {}

Field Field::child(const YAML::Node& node, std::string path) const {
  return Field(node, std::move(path), file_, node_.Mark());
}

SourceLocation Field::where() const {
  YAML::Mark mark = node_.IsDefined() ? node_.Mark() : parent_mark_;
  if (mark.is_null())
    mark = parent_mark_;
  SourceLocation loc;
  loc.file = *file_;
  loc.line = mark.is_null() ? 1 : mark.line + 1;
  loc.column = mark.is_null() ? 1 : mark.column + 1;
  return loc;
}

void Field::fail(const std::string& problem, const std::string& expected) const {
  std::string msg = where().str() + ": " + (path_.empty() ? "" : path_ + ": ") + problem;
  if (!expected.empty())
    msg += "; expected " + expected;
  throw YamlError(msg);
}

double Field::number() const {
  double v = 0.0;
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, v))
    fail("got " + describe(node_), "a number");
  if (!std::isfinite(v))
    fail("got " + describe(node_), "a finite number");
  return v;
}

double Field::number(double lo, double hi, bool lo_open, bool hi_open) const {
  const double v = number();
  const bool below = lo_open ? v <= lo : v < lo;
  const bool above = hi_open ? v >= hi : v > hi;
  if (below || above) {
    std::string range;
    if (std::isinf(hi))
      range = lo_open ? "greater than " + formatNumber(lo) : "at least " + formatNumber(lo);
    else if (std::isinf(lo))
      range = hi_open ? "less than " + formatNumber(hi) : "at most " + formatNumber(hi);
    else
      range = "in " + std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " +
              formatNumber(hi) + (hi_open ? ")" : "]");
    fail(formatNumber(v) + " is out of range", "a number " + range);
  }
  return v;
}

long long Field::integer(long long lo, long long hi) const {
  long long v = 0;
  if (!node_.IsScalar() || !YAML::convert<long long>::decode(node_, v))
    fail("got " + describe(node_), "a whole number");
  if (v < lo || v > hi) {
    fail(std::to_string(v) + " is out of range",
         "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

std::uint64_t Field::seed() const {
  long long v = 0;
  const std::string expected = std::string("a seed: ") + kSeedRule;
  if (!node_.IsScalar() || !YAML::convert<long long>::decode(node_, v))
    fail("got " + describe(node_), expected);
  if (v < 1 || !validSeed(static_cast<std::uint64_t>(v)))
    fail(std::to_string(v) + " is out of range", expected);
  return static_cast<std::uint64_t>(v);
}

bool Field::boolean() const {
  bool v = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, v))
    fail("got " + describe(node_), "true or false");
  return v;
}

std::string Field::string() const {
  if (!node_.IsScalar() || node_.Scalar().empty())
    fail("got " + describe(node_), "a text value");
  return node_.Scalar();
}

std::string Field::word(std::initializer_list<const char*> choices) const {
  const std::vector<std::string> words(choices.begin(), choices.end());
  const std::string v = string();
  if (std::find(words.begin(), words.end(), v) != words.end())
    return v;
  const std::string near = nearestWord(v, words);
  fail("'" + v + "' is not allowed" + (near.empty() ? "" : " (did you mean '" + near + "'?)"),
       "one of " + joined(words));
}

std::vector<double> Field::numbers(size_t n) const {
  const std::string expected =
      "a list of " + std::to_string(n) + " numbers, like [" + (n == 3 ? "0, 0.5, 1" : "...") + "]";
  if (!node_.IsSequence() || node_.size() != n)
    fail("got " + describe(node_), expected);
  std::vector<double> out;
  for (const Field& item : items())
    out.push_back(item.number());
  return out;
}

Eigen::Vector3d Field::vec3() const {
  const auto v = numbers(3);
  return {v[0], v[1], v[2]};
}

std::pair<double, double> Field::range() const {
  if (!node_.IsSequence() || node_.size() != 2)
    fail("got " + describe(node_), "a range [low, high]");
  const auto v = numbers(2);
  if (v[0] > v[1])
    fail("the range is empty (low " + formatNumber(v[0]) + " > high " + formatNumber(v[1]) + ")",
         "low <= high");
  return {v[0], v[1]};
}

std::vector<Field> Field::items() const {
  if (!node_.IsSequence())
    fail("got " + describe(node_), "a list");
  std::vector<Field> out;
  for (size_t i = 0; i < node_.size(); ++i)
    out.push_back(child(node_[i], path_ + "[" + std::to_string(i) + "]"));
  return out;
}

Fields::Fields(const Field& map, std::initializer_list<const char*> keys)
    : map_(map), keys_(keys.begin(), keys.end()) {
  if (!map_.isMap())
    map_.fail("got " + describe(map_.node()), "a mapping with keys " + joined(keys_));
  const std::string here = map_.path().empty() ? "the top level" : "'" + map_.path() + "'";
  std::vector<std::string> seen;
  for (auto it = map_.node().begin(); it != map_.node().end(); ++it) {
    // The key's own location, and no path prefix: the message names the mapping itself.
    const Field key = map_.child(it->first, "");
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    if (std::find(keys_.begin(), keys_.end(), k) == keys_.end()) {
      const std::string near = nearestWord(k, keys_);
      key.fail("unknown key '" + k + "' in " + here +
                   (near.empty() ? "" : " (did you mean '" + near + "'?)"),
               "one of " + joined(keys_));
    }
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
      key.fail("key '" + k + "' appears twice in " + here, "each key once");
    seen.push_back(k);
  }
}

bool Fields::has(const char* key) const {
  assert(std::find(keys_.begin(), keys_.end(), key) != keys_.end());
  const YAML::Node v = map_.node()[key];
  return v.IsDefined() && !v.IsNull();
}

Field Fields::optional(const char* key) const {
  assert(std::find(keys_.begin(), keys_.end(), key) != keys_.end());
  const std::string path = map_.path().empty() ? key : map_.path() + "." + key;
  const YAML::Node& parent = map_.node();
  return map_.child(parent[key], path);
}

Field Fields::get(const char* key) const {
  if (!has(key)) {
    const std::string here = map_.path().empty() ? "the top level" : "'" + map_.path() + "'";
    map_.fail("missing key '" + std::string(key) + "' in " + here);
  }
  return optional(key);
}

const char* Fields::oneOf(std::initializer_list<const char*> keys) const {
  const char* found = nullptr;
  std::vector<std::string> names(keys.begin(), keys.end());
  for (const char* k : keys) {
    if (!has(k))
      continue;
    if (found)
      optional(k).fail("both '" + std::string(found) + "' and '" + k + "' are given",
                       "exactly one of " + joined(names));
    found = k;
  }
  if (!found)
    map_.fail("none of " + joined(names) + " is given", "exactly one of them");
  return found;
}

void Fields::forbid(std::initializer_list<const char*> keys, const std::string& why) const {
  for (const char* k : keys) {
    if (has(k))
      optional(k).fail("'" + std::string(k) + "' is not allowed here: " + why);
  }
}

namespace {

/// The text with CR LF and lone CR (old Mac files) as LF: YAML reads a lone CR as no line break
/// at all, so a file saved that way was one long line and a syntax error.
std::string withLineFeeds(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r')
      out += text[i];
    else if (i + 1 >= text.size() || text[i + 1] != '\n')
      out += '\n';
  }
  return out;
}

}  // namespace

Field parseYaml(const std::string& text, const std::string* file) {
  try {
    YAML::Node root = YAML::Load(withLineFeeds(text));
    return Field(root, "", file, YAML::Mark());
  } catch (const YAML::DeepRecursion& e) {
    SourceLocation loc{*file, e.mark.line + 1, e.mark.column + 1};
    throw YamlError(loc.str() + ": nested " + std::to_string(e.depth()) +
                    " levels deep, deeper than YAML is read here; a scenario needs a few levels "
                    "(see scenarios/README.md)");
  } catch (const YAML::ParserException& e) {
    SourceLocation loc{*file, e.mark.line + 1, e.mark.column + 1};
    throw YamlError(loc.str() + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace defvol::yaml

namespace defvol {

std::string SourceLocation::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace defvol
