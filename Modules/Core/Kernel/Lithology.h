// The lithology pattern names of ../shared/spec/lithology.md.
#pragma once

#include <string>
#include <vector>

namespace geosketch
{
/// The known pattern names, in the order of the specification.
const std::vector<std::string>& lithologyNames();
bool isLithologyName(const std::string& name);
/// "sandstone, siltstone, ..." for error messages.
std::string lithologyNameList();
}
