#include "env/settings_table.h"

#include <charconv>
#include <sstream>

namespace walkopt {

bool Bound::Holds(double v) const {
  if (zero_ok && v == 0) return true;
  const bool above_min = min_open ? v > min : v >= min;
  const bool below_max = max_open ? v < max : v <= max;
  return above_min && below_max;  // false for NaN
}

std::string Bound::Describe() const {
  std::ostringstream out;
  out << "must be ";
  if (max >= 1e300) {
    out << (min_open ? "> " : ">= ") << min;
  } else if (min <= -1e300) {
    out << (max_open ? "< " : "<= ") << max;
  } else {
    out << "in " << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
  }
  if (*unit) out << " " << unit;
  if (*note) out << " " << note;
  return out.str();
}

std::string ListNames(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

std::string ShortestNumber(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

void SettingsText::Number(const char* key, double value, const Bound&) {
  std::ostringstream out;
  out << value;
  out_.emplace_back(key, out.str());
}

void SettingsText::TextList(const char* key, const std::vector<std::string>& value) {
  std::string text;
  for (const auto& v : value) text += (text.empty() ? "" : ",") + v;
  out_.emplace_back(key, "[" + text + "]");
}

void SettingsText::NumberList(const char* key, const std::vector<double>& value) {
  std::ostringstream out;
  for (size_t i = 0; i < value.size(); ++i) out << (i ? "," : "") << value[i];
  out_.emplace_back(key, "[" + out.str() + "]");
}

}  // namespace walkopt
