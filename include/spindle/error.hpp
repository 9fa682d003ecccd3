#pragma once
/// @file error.hpp
/// @brief The exception hierarchy of spindle: every failure names the file, the element and the reason.

#include <stdexcept>
#include <string>

namespace spindle {

/// Base of every exception spindle throws. The message reads
/// "<file>: <element>: <reason>" (parts that do not apply are left out).
class Error : public std::runtime_error {
 public:
  Error(const std::string& file, const std::string& element, const std::string& reason);
  explicit Error(const std::string& reason);

  const std::string& file() const noexcept { return file_; }
  const std::string& element() const noexcept { return element_; }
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
