#pragma once
// The report's index.html: one self-contained page (inline style and script, no
// external fonts or scripts) that shows every figure with its caption, or a note
// where a figure could not be drawn, the tables, and links to the CSV exports.
// An inline script counts the images that loaded and writes the count into the
// page (element #image-check), so a headless browser can verify the page.

#include <optional>
#include <string>
#include <vector>

namespace windbob::reports {

std::string html_escape(const std::string& text);

struct HtmlTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // plain text, escaped on output
};

// A figure as the page shows it. Paths are relative to index.html.
struct PageFigure {
  std::string id;       // anchor, e.g. "fig07"
  std::string title;    // e.g. "Fig. 7 — Estimators on the simulated scenario"
  std::string caption;  // plain text
  std::optional<std::string> png, svg, data, script;  // absent: not drawn
  std::string note;                                   // shown instead of the image when not drawn
  bool failed = false;                                // the note reports an error, not missing data
  std::vector<HtmlTable> tables;                      // shown under the figure
};

struct PageLink {
  std::string href, text, detail;
};

struct ReportPage {
  std::string title;
  std::vector<std::string> intro;  // paragraphs, plain text
  std::vector<PageFigure> figures;
  std::vector<HtmlTable> tables;  // after the figures
  std::vector<PageLink> csv_links;
  std::string footer;
};

std::string render_html(const ReportPage& page);

}  // namespace windbob::reports
