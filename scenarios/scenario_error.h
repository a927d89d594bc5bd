#pragma once

// The one kind of error a bad scenario, sweep or --set flag raises: located at its key.

#include <stdexcept>
#include <string>

namespace sampleline::scenarios {

/// A located input error: one line, "FILE:LINE:COL: KEY: PROBLEM (value V; allowed: A)".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, std::string value,
                std::string problem, std::string allowed);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when not known
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string file_;
  int line_, column_;
  std::string key_, value_, allowed_;
};

}  // namespace sampleline::scenarios
