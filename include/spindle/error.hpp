#pragma once
/// @file error.hpp
/// @brief The exception hierarchy of spindle: every failure names the file, the element and the reason.

#include <stdexcept>
#include <string>

/// Everything spindle declares. Frames, units and coordinate ordering follow docs/conventions.md.
namespace spindle {

/// Base of every exception spindle throws. The message reads
/// `<file>: <element>: <reason>` (parts that do not apply are left out).
class Error : public std::runtime_error {
 public:
  /// An error in `file` (a path, or "" if none) at `element` (e.g. "joint 'LLKnee'", or ""),
  /// for `reason`; what() is the three joined by ": ", empty parts left out.
  Error(const std::string& file, const std::string& element, const std::string& reason);
  /// An error with no file and no element: what() is `reason`.
  explicit Error(const std::string& reason);

  /// The file the error is in ("" if none).
  const std::string& file() const noexcept { return file_; }
  /// The element of the file or model (joint, link, module, row, ...; "" if none).
  const std::string& element() const noexcept { return element_; }
  /// Why it failed, without file and element.
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string file_, element_, reason_;
};

/// Malformed or inconsistent input files (URDF, YAML, CSV, command-line vectors).
class ParseError : public Error {
 public:
  using Error::Error;
};

/// A model that loads but is inconsistent (unknown joint, wrong dimension, ...).
class ModelError : public Error {
 public:
  using Error::Error;
};

/// A numerical failure: singular matrix, non-converging solve, non-finite result.
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace spindle
