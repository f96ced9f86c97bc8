#include "experiments/ompl_log.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

#include "core/input_file.h"
#include "core/parse_number.h"

namespace defvol {

int OmplLogPlanner::column(const std::string& property) const {
  for (size_t k = 0; k < properties.size(); ++k) {
    const std::string& p = properties[k];
    if (p.size() > property.size() && p.compare(0, property.size(), property) == 0 &&
        p[property.size()] == ' ')
      return static_cast<int>(k);
  }
  return -1;
}

std::string omplLogText(const OmplLog& log) {
  std::ostringstream out;
  out << "OMPL version " << log.version << "\n";
  out << "Experiment " << log.experiment << "\n";
  out << log.experiment_properties.size() << " experiment properties\n";
  for (const std::string& p : log.experiment_properties)
    out << p << "\n";
  out << "Running on " << log.host << "\n";
  out << "Starting at " << log.started << "\n";
  out << "<<<|\n" << log.setup << "|>>>\n";
  out << "<<<|\n" << log.cpu << "|>>>\n";
  out << log.seed << " is the random seed\n";
  out << log.time_limit << " seconds per run\n";
  out << log.memory_limit << " MB per run\n";
  out << log.runs_per_planner << " runs per planner\n";
  out << log.total_seconds << " seconds spent to collect the data\n";
  out << log.enums.size() << " enum type\n";
  for (const std::vector<std::string>& e : log.enums) {
    for (size_t k = 0; k < e.size(); ++k)
      out << (k ? "|" : "") << e[k];
    out << "\n";
  }
  out << log.planners.size() << " planners\n";
  for (const OmplLogPlanner& p : log.planners) {
    out << p.name << "\n";
    out << p.common.size() << " common properties\n";
    for (const auto& [key, value] : p.common)
      out << key << " = " << value << "\n";
    out << p.properties.size() << " properties for each run\n";
    for (const std::string& property : p.properties)
      out << property << "\n";
    out << p.runs.size() << " runs\n";
    for (const std::vector<std::string>& run : p.runs) {
      for (const std::string& value : run)
        out << value << "; ";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

namespace {

/// The log's lines with their numbers, read front to back; every failure names the line.
class LineReader {
 public:
  LineReader(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  /// The next line without its '\n'; the end of the file is an error naming `expected`.
  std::string next(const std::string& expected) {
    if (at_ >= text_.size())
      fail("the file ends", expected);
    const size_t end = text_.find('\n', at_);
    if (end == std::string::npos)
      fail("the last line has no newline (a log cut short?)", expected);
    std::string line = text_.substr(at_, end - at_);
    at_ = end + 1;
    ++line_;
    return line;
  }

  /// A line "PREFIX rest": returns rest.
  std::string after(const std::string& prefix) {
    const std::string line = next("'" + prefix + " ...'");
    if (line.compare(0, prefix.size() + 1, prefix + " ") != 0)
      fail("got '" + line + "'", "'" + prefix + " ...'");
    return line.substr(prefix.size() + 1);
  }

  /// A line "N SUFFIX" with N a whole number in [0, hi]: returns N.
  long long count(const std::string& suffix, long long hi = 100'000'000) {
    const std::string line = next("'N " + suffix + "'");
    const std::string word = firstWord(line, suffix);
    long long n = -1;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
    if (ec != std::errc() || end != word.data() + word.size() || n < 0 || n > hi)
      fail("got '" + line + "'",
           "a whole number from 0 to " + std::to_string(hi) + ", then '" + suffix + "'");
    return n;
  }

  /// A line "X SUFFIX" with X a finite number.
  double number(const std::string& suffix) {
    const std::string line = next("'X " + suffix + "'");
    const std::optional<double> x = parseNumber(firstWord(line, suffix));
    if (!x || !std::isfinite(*x))
      fail("got '" + line + "'", "a number, then '" + suffix + "'");
    return *x;
  }

  /// Lines up to "|>>>", each with its '\n', after a "<<<|" line.
  std::string block() {
    if (next("'<<<|'") != "<<<|")
      fail("no '<<<|' where a block starts", "'<<<|'");
    std::string body;
    for (std::string line = next("'|>>>'"); line != "|>>>"; line = next("'|>>>'"))
      body += line + "\n";
    return body;
  }

  bool done() const { return at_ >= text_.size(); }

  [[noreturn]] void fail(const std::string& problem, const std::string& expected) const {
    throw Error{path_ + ":" + std::to_string(line_) + ": " + problem + "; expected " + expected +
                " (an OMPL benchmark log as defvol writes it)"};
  }

 private:
  std::string firstWord(const std::string& line, const std::string& suffix) const {
    const size_t space = line.find(' ');
    if (space == std::string::npos || line.substr(space + 1) != suffix)
      fail("got '" + line + "'", "'N " + suffix + "'");
    return line.substr(0, space);
  }

  const std::string& text_;
  const std::string& path_;
  size_t at_ = 0;
  int line_ = 0;
};

/// "v1; v2; ...; " → the values, exactly n of them.
std::vector<std::string> runValues(const std::string& line, size_t n, const LineReader& in) {
  std::vector<std::string> values;
  size_t at = 0;
  while (at < line.size()) {
    const size_t end = line.find("; ", at);
    if (end == std::string::npos)
      in.fail("a run line that does not end in '; '", std::to_string(n) + " values, each + '; '");
    values.push_back(line.substr(at, end - at));
    at = end + 2;
  }
  if (values.size() != n)
    in.fail("a run with " + std::to_string(values.size()) + " values",
            std::to_string(n) + ", one per property");
  for (const std::string& v : values) {
    if (!v.empty() && !parseNumber(v))
      in.fail("the run value '" + v + "'", "numbers (or nothing, for no value)");
  }
  return values;
}

OmplLogPlanner readPlanner(LineReader& in) {
  OmplLogPlanner p;
  p.name = in.next("a planner's name");
  if (p.name.empty() || p.name.find(' ') != std::string::npos)
    in.fail("the planner name '" + p.name + "'", "one word such as geometric_PRM");
  const long long common = in.count("common properties", 10'000);
  for (long long k = 0; k < common; ++k) {
    const std::string line = in.next("'key = value'");
    const size_t eq = line.find(" = ");
    if (eq == std::string::npos)
      in.fail("got '" + line + "'", "'key = value'");
    p.common.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  const long long properties = in.count("properties for each run", 10'000);
  for (long long k = 0; k < properties; ++k) {
    const std::string line = in.next("'name TYPE'");
    const size_t space = line.rfind(' ');
    const std::string type = space == std::string::npos ? "" : line.substr(space + 1);
    if (type != "REAL" && type != "INTEGER" && type != "BOOLEAN" && type != "ENUM")
      in.fail("got '" + line + "'", "'name TYPE', TYPE one of REAL, INTEGER, BOOLEAN, ENUM");
    p.properties.push_back(line);
  }
  const long long runs = in.count("runs");
  for (long long k = 0; k < runs; ++k)
    p.runs.push_back(runValues(in.next("a run's values"), p.properties.size(), in));
  if (in.next("'.'") != ".")
    in.fail("planner progress data or other lines after the runs", "'.'");
  return p;
}

OmplLog readLog(LineReader& in) {
  OmplLog log;
  log.version = in.after("OMPL version");
  log.experiment = in.after("Experiment");
  const long long properties = in.count("experiment properties", 10'000);
  for (long long k = 0; k < properties; ++k)
    log.experiment_properties.push_back(in.next("an experiment property"));
  log.host = in.after("Running on");
  log.started = in.after("Starting at");
  log.setup = in.block();
  log.cpu = in.block();
  log.seed = static_cast<std::uint64_t>(in.count("is the random seed", (1LL << 62)));
  log.time_limit = in.number("seconds per run");
  log.memory_limit = in.number("MB per run");
  log.runs_per_planner = in.count("runs per planner");
  log.total_seconds = in.number("seconds spent to collect the data");
  const long long enums = in.count("enum type", 1'000);
  for (long long k = 0; k < enums; ++k) {
    std::vector<std::string> words;
    std::stringstream line(in.next("'name|value|...'"));
    for (std::string w; std::getline(line, w, '|');)
      words.push_back(w);
    if (words.size() < 2)
      in.fail("an enum with no values", "'name|value|...'");
    log.enums.push_back(std::move(words));
  }
  const long long planners = in.count("planners", 10'000);
  for (long long k = 0; k < planners; ++k)
    log.planners.push_back(readPlanner(in));
  if (!in.done())
    in.fail("more lines after the last planner", "the end of the file");
  return log;
}

}  // namespace

Result<OmplLog> parseOmplLog(const std::string& text, const std::string& path) {
  try {
    LineReader in(text, path);
    return readLog(in);
  } catch (const Error& e) {
    return e;
  }
}

Result<OmplLog> readOmplLog(const std::string& path) {
  Result<std::string> text = readInputFile(path, "OMPL benchmark log", 256u << 20);
  if (!text)
    return text.error();
  return parseOmplLog(text.value(), path);
}

}  // namespace defvol
