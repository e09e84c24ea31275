#pragma once
// report.html: one self-contained page per run or trials campaign, for reading in a browser.
// Images are embedded as base64 data URIs, the CSS is inline, there is no script and no
// external resource. Every text that comes from a project or a run is escaped.

#include <string>
#include <vector>

#include "backend/service/report.h"

namespace fc {

// A PNG shown in the page.

// Replaces & < > " ' by their character references (safe in text and in quoted attributes).
std::string HtmlEscape(const std::string& text);

// Standard base64 (RFC 4648, with '=' padding).
std::string Base64Encode(const std::string& bytes);

// The page of one run: project name and description, the outcome banner, summary numbers,
// the images, the timing table (thesis Table 3.1) with its per-arm totals, the step table
// and the success criteria. Throws std::runtime_error naming a PNG that cannot be read.
std::string RunReportHtml(const Project& project, const RunResult& run,
                          const std::vector<HtmlImage>& images);

// The page of a trials campaign: success rate banner, cycle-time statistics of the
// successes, the images, the failure groups with their seeds, and one row per trial.
std::string TrialsReportHtml(const Project& project, const std::vector<RunResult>& runs,
                             const TrialsSummary& summary, const std::vector<HtmlImage>& images);

}  // namespace fc
