// SPDX-License-Identifier: MIT
#pragma once
// The header line every CSV file of pdem's starts with: the column names
// (the JSON field names), one line, which numpy.genfromtxt(names=True),
// pandas.read_csv and csv.DictReader take as names. Each column's unit is in
// the JSON document beside the file (its "units" object) and in
// docs/output.md. (pdem before 0.1.0's commit of this change wrote a second
// line of units; perf/ and paper/ read both.)

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pdem::damper {

// The unit of an output field ("f": "Hz") or of a scene key, a sweep's case
// column ("enclosure.height": "m"), as docs/output.md and docs/scene.md give
// it, in short ASCII form ("J/cycle" for "J per cycle"): "-" for a count, a
// flag, a pure number or text. Throws
// std::logic_error for a name no table holds (a column added without its unit).
std::string field_unit(const std::string& name);

// "name,name,...\n"; throws std::logic_error for a name without a unit.
std::string csv_header(const std::vector<std::string>& names);

// {"name": "unit", ...} for the names.
nlohmann::json field_units(const std::vector<std::string>& names);

// The units of the columns of CSV text pdem wrote (its header line), for the
// JSON document beside it.
nlohmann::json csv_units(const std::string& csv);

// Text as one CSV field (RFC 4180): quoted, its quotes doubled.
std::string csv_text(const std::string& text);

}  // namespace pdem::damper
