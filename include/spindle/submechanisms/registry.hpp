#pragma once
/// @file registry.hpp
/// @brief From a module's type string to its implementation.

#include <string>
#include <vector>

#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// What a type string denotes: a serial chain (SerialModule), the free flyer (FreeFlyerModule),
/// NUMERICAL (NumericalModule), a type of the analytical library (implemented or not; see
/// implementedAnalyticalTypes()), or none of these.
enum class ModuleKind { Serial, FreeFlyer, Numerical, Analytical, Unknown };

/// Classifies a type string: the book's names (1-RRPR, 2-SPRR+1U, ...), the public HyRoDyn names
/// (rrPr, 2SPRR+1U, NUMERICAL, ...) and serial labels (R, RR, 3R, 6R, serial, ...).
ModuleKind classifyModuleType(const std::string& type);
/// The canonical name of an analytical type ("1-RRPR" for "rrPr"), or the type itself.
std::string canonicalModuleType(const std::string& type);
/// The analytical types that are implemented, by canonical name.
std::vector<std::string> implementedAnalyticalTypes();

/// Builds the module for a spec. Analytical and NUMERICAL modules read their module URDF
/// (spec.file_path); a NUMERICAL module without one closes its loops on `tree_urdf`. Throws
/// ModelError for a type that is unknown or not implemented — an unknown type never silently
/// becomes serial.
SubmechanismPtr createSubmechanism(const ModuleSpec& spec, const std::string& source_file,
                                   const std::string& tree_urdf = "");

}  // namespace spindle
