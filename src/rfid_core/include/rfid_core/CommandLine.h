// Minimal strict command-line parsing for the offline CLIs: `--name value` options and `--name` flags,
// declared with their help text. Unknown options, missing values and bad numbers are refused with a
// message naming the option and what it accepts.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfid_core {

class CommandLineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  CommandLine(std::string program, std::string summary);

  // An option taking a value; `required` options without a value make parse() fail.
  void option(const std::string& name, const std::string& help, const std::string& default_value = "",
              bool required = false);
  void flag(const std::string& name, const std::string& help);

  // Returns false if --help was given (help() printed by the caller); throws CommandLineError otherwise.
  bool parse(int argc, const char* const* argv);

  bool given(const std::string& name) const;  // set on the command line (or flag present)
  std::string get(const std::string& name) const;
  double getDouble(const std::string& name, double min, double max) const;
  long long getInt(const std::string& name, long long min, long long max) const;
  // Comma-separated list, empty items dropped.
  std::vector<std::string> getList(const std::string& name) const;
  // Comma-separated numbers; `count` >= 0 requires exactly that many.
  std::vector<double> getDoubles(const std::string& name, int count) const;

  std::string help() const;

 private:
  struct Spec {
    std::string help, default_value;
    bool is_flag = false, required = false;
  };
  const Spec& spec(const std::string& name) const;

  std::string program_, summary_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace rfid_core
