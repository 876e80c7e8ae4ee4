#pragma once
// Parameter expressions of Hopsan model files: numbers (with exponents), + - * / ^, parentheses,
// unary minus and names of system parameters. ^ is right-associative and binds tighter than
// unary minus (-2^2 = -4), as in common mathematical notation.

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace koppla::hmf {

// Looks up a name; nullopt if unknown.
using NameLookup = std::function<std::optional<double>(std::string_view name)>;

// Evaluates `text`; throws koppla::Error "<context>: <what> in '<text>'" on a syntax error, an
// unknown name or a non-finite result.
double evaluate(std::string_view text, const NameLookup& lookup, std::string_view context);

// True if `text` is a plain number (no names, no operators).
bool isPlainNumber(std::string_view text);

} // namespace koppla::hmf
