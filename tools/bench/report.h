// A measurement's report, Markdown and JSON, as `hamstrip bench` and `hamstrip scale` render it.
#pragma once

#include <filesystem>
#include <string>

namespace hamstrip::bench
{

// The two renderings of one run. The commands print one of them on the terminal and write both
// only to a file named on their command line: the published pages in docs/ are remade on
// purpose (scripts/regenerate_results.sh), never as a side effect of a measurement.
struct Report
{
    std::string markdown, json;
};

// Where the JSON goes beside a Markdown report: docs/results.md -> docs/results.json.
inline std::string json_beside(const std::string& markdown_path)
{
    return std::filesystem::path(markdown_path).replace_extension(".json").string();
}

} // namespace hamstrip::bench
