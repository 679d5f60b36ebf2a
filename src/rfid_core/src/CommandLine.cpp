#include "rfid_core/CommandLine.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rfid_core {

CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

void CommandLine::option(const std::string& name, const std::string& help, const std::string& default_value,
                         bool required) {
  order_.push_back(name);
  specs_[name] = Spec{help, default_value, false, required};
}

void CommandLine::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{help, "", true, false};
}

const CommandLine::Spec& CommandLine::spec(const std::string& name) const {
  const auto it = specs_.find(name);
  if (it == specs_.end()) throw std::logic_error("CommandLine: option --" + name + " was never declared");
  return it->second;
}

bool CommandLine::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") return false;
    if (arg.rfind("--", 0) != 0) throw CommandLineError(program_ + ": unexpected argument '" + arg + "'");
    std::string name = arg.substr(2), value;
    const auto eq = name.find('=');
    bool inline_value = false;
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    const auto it = specs_.find(name);
    if (it == specs_.end()) throw CommandLineError(program_ + ": unknown option --" + name + " (see --help)");
    if (it->second.is_flag) {
      if (inline_value) throw CommandLineError(program_ + ": --" + name + " takes no value");
      values_[name] = "1";
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argc) throw CommandLineError(program_ + ": --" + name + " needs a value");
      value = argv[++i];
    }
    values_[name] = value;
  }
  for (const auto& [name, s] : specs_) {
    if (s.required && values_.count(name) == 0) {
      throw CommandLineError(program_ + ": --" + name + " is required (" + s.help + ")");
    }
  }
  return true;
}

bool CommandLine::given(const std::string& name) const {
  spec(name);
  return values_.count(name) != 0;
}

std::string CommandLine::get(const std::string& name) const {
  const Spec& s = spec(name);
  const auto it = values_.find(name);
  return it != values_.end() ? it->second : s.default_value;
}

double CommandLine::getDouble(const std::string& name, double min, double max) const {
  const std::string text = get(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << program_ << ": --" << name << " must be a number in [" << min << ", " << max << "], got '" << text << "'";
    throw CommandLineError(s.str());
  }
  return v;
}

long long CommandLine::getInt(const std::string& name, long long min, long long max) const {
  const std::string text = get(name);
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < min || v > max) {
    throw CommandLineError(program_ + ": --" + name + " must be an integer in [" + std::to_string(min) + ", " +
                           std::to_string(max) + "], got '" + text + "'");
  }
  return v;
}

std::vector<std::string> CommandLine::getList(const std::string& name) const {
  std::vector<std::string> items;
  std::stringstream in(get(name));
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b != std::string::npos) items.push_back(item.substr(b, e - b + 1));
  }
  return items;
}

std::vector<double> CommandLine::getDoubles(const std::string& name, int count) const {
  std::vector<double> values;
  for (const auto& item : getList(name)) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) {
      throw CommandLineError(program_ + ": --" + name + ": '" + item + "' is not a finite number");
    }
    values.push_back(v);
  }
  if (count >= 0 && static_cast<int>(values.size()) != count) {
    throw CommandLineError(program_ + ": --" + name + " needs " + std::to_string(count) +
                           " comma-separated numbers, got " + std::to_string(values.size()));
  }
  return values;
}

std::string CommandLine::help() const {
  std::ostringstream s;
  s << "usage: " << program_ << " [options]\n" << summary_ << "\n\noptions:\n";
  for (const auto& name : order_) {
    const Spec& sp = specs_.at(name);
    s << "  --" << name << (sp.is_flag ? "" : " <value>") << "\n      " << sp.help;
    if (sp.required) s << " (required)";
    else if (!sp.is_flag && !sp.default_value.empty()) s << " (default: " << sp.default_value << ")";
    s << "\n";
  }
  return s.str();
}

}  // namespace rfid_core
