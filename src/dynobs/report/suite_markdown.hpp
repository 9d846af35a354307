#pragma once
/// RESULTS.md of `dynobs bench SUITE_DIR --out DIR` (docs/evaluation.md): the tables of the
/// scores and totals that suite_report.hpp computes, and the one-line summaries.
#include <string>
#include <vector>

#include "dynobs/report/suite_report.hpp"

namespace dynobs {

/// What the report says about how it was made (command, machine, date).
struct SuiteReportHeader {
    std::string command;
    std::string machine;
    std::string date;
};

/// RESULTS.md: per variant a table of scenarios with its total row per ground-truth selection
/// (all agents, moving agents); with two variants a side-by-side table; the Table I timing, the
/// worst three scenarios (lowest MOTA of all agents) and the plots of the first variant.
std::string SuiteResultsMarkdown(const std::vector<SuiteVariant>& variants,
                                 const SuiteReportHeader& header);

/// The timing as a Markdown table in the rows of the paper's Table I, beside the paper's values.
std::string PaperTimingTable(const PaperTiming& timing);

/// The README's one-line summary of a total ("all agents: MOTA 93.1 %, MOTP 0.052 m, ...").
std::string SuiteTotalLine(const SuiteTotal& total);

}  // namespace dynobs
