#include "scenarios/scenario_error.h"

#include "scenarios/utf8_text.h"

namespace sampleline::scenarios {

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             std::string value, std::string problem, std::string allowed)
    : std::runtime_error([&] {
        // One line whatever the input holds: every part is escaped.
        std::string s = detail::Escape(file);
        if (line > 0) {
          // Piece by piece: GCC 12 at -O3 reports a false -Wrestrict overlap for
          // ":" + std::to_string(line) once this constructor has a file of its own.
          s += ':';
          s += std::to_string(line);
          s += ':';
          s += std::to_string(column);
        }
        s += ": ";
        // A --set flag already names its key.
        if (!key.empty() && file.rfind("--set " + key + "=", 0) != 0)
          s += detail::Escape(key) + ": ";
        s += detail::Escape(problem);
        if (!value.empty() || !allowed.empty()) {
          s += " (";
          if (!value.empty()) s += "value " + detail::Escape(value);
          if (!value.empty() && !allowed.empty()) s += "; ";
          if (!allowed.empty()) s += "allowed: " + detail::Escape(allowed);
          s += ")";
        }
        return s;
      }()),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

}  // namespace sampleline::scenarios
