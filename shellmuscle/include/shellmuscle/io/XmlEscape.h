#pragma once
/// @file
/// Escaping of text written into XML attributes and comments (the VTK .vtp/.pvd writers).

#include <string>

namespace shellmuscle {

/// The text with &, <, > and " replaced by their XML entities.
std::string escapeXml(const std::string& text);

}  // namespace shellmuscle
