#include "dlm/training/command_set.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace s2t::dlm::training {
namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

std::string lineField(std::size_t line) {
  return "line " + std::to_string(line);
}

// from_chars rather than strtod: it ignores the locale and stops at blanks, so "1,5" or "1.5 m"
// is an error instead of a silently different number.
double number(const std::string& field, const char* column, std::size_t line, const std::string& source) {
  double v = 0;
  const char* begin = field.data() + (field.size() > 1 && field[0] == '+' ? 1 : 0);
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw CommandSetError(source, std::string(column) + " is not a number: '" + field + "'", lineField(line));
  if (!std::isfinite(v))
    throw CommandSetError(source, std::string(column) + " is not finite: '" + field + "'", lineField(line));
  return v;
}

int parts(const std::string& field, std::size_t line, const std::string& source) {
  int v = 0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end || v < 1)
    throw CommandSetError(source, "parts is not an integer >= 1: '" + field + "'", lineField(line));
  return v;
}

}  // namespace

const char* commandSetHeader() {
  return "command\tx_m\ty_m\ttheta_deg\tparts\tkind";
}

CommandSet parseCommandSet(const std::string& text, const std::string& source) {
  CommandSet set;
  set.source = source;
  std::istringstream in(text);
  std::string line;
  std::size_t number_of_line = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!header) {
      if (line != commandSetHeader())
        throw CommandSetError(source, "the header must be '" + std::string(commandSetHeader()) + "' (tab-separated)",
                              lineField(number_of_line));
      header = true;
      continue;
    }
    const auto f = splitTabs(line);
    if (f.size() != 6)
      throw CommandSetError(source, "expected 6 tab-separated fields, found " + std::to_string(f.size()),
                            lineField(number_of_line));
    CommandCase c;
    c.line = number_of_line;
    c.command = f[0];
    if (c.command.find_first_not_of(' ') == std::string::npos)
      throw CommandSetError(source, "the command is empty", lineField(number_of_line));
    c.expected.x = number(f[1], "x_m", number_of_line, source);
    c.expected.y = number(f[2], "y_m", number_of_line, source);
    c.expected.theta = number(f[3], "theta_deg", number_of_line, source) * M_PI / 180.0;
    c.parts = parts(f[4], number_of_line, source);
    c.kind = f[5];
    if (c.kind.find_first_not_of(' ') == std::string::npos)
      throw CommandSetError(source, "the kind is empty", lineField(number_of_line));
    set.cases.push_back(std::move(c));
  }
  if (!header) throw CommandSetError(source, "empty: no header line");
  if (set.cases.empty()) throw CommandSetError(source, "no command after the header");
  return set;
}

CommandSet readCommandSet(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CommandSetError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CommandSetError(path, "cannot read the file");
  return parseCommandSet(text.str(), path);
}

}  // namespace s2t::dlm::training
