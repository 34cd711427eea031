// SPDX-License-Identifier: MIT
#pragma once
// The two header lines every CSV file of pdem's starts with: the column
// names (the JSON field names), then each column's unit, so that a program
// reading the file needs no other document to know what it holds.
// (pandas: read_csv(path, header=[0, 1]), or skiprows=[1] for names only.)

#include <string>
#include <vector>

namespace pdem::damper {

// The unit of an output field ("f": "Hz") or of a scene key, a sweep's case
// column ("enclosure.height": "m"), as docs/output.md and docs/scene.md give
// it, in short ASCII form ("J/cycle" for "J per cycle"): "-" for a count, a
// flag, a pure number or text. Throws
// std::logic_error for a name no table holds (a column added without its unit).
std::string field_unit(const std::string& name);

// "name,name,...\nunit,unit,...\n".
std::string csv_header(const std::vector<std::string>& names);

// Text as one CSV field (RFC 4180): quoted, its quotes doubled.
std::string csv_text(const std::string& text);

}  // namespace pdem::damper
