#pragma once
// A reach envelope's filled cells as CSV: x,y,z of each cell's centre (m, figure frame).

#include <string>

#include "humanik/reach.hpp"

namespace taskanim::exporting {

/// Written to a temporary file renamed into place.
void writeReachCells(const std::string& path, const humanik::ReachEnvelope& env);

}  // namespace taskanim::exporting
