#include "reports/html_page.h"

namespace windbob::reports {

namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; max-width: 1280px;
       margin: 1.5em auto; padding: 0 1em; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ccc; }
nav a { margin-right: 0.8em; }
figure { margin: 1em 0 2em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { margin-top: 0.4em; font-size: 0.95em; }
.files { font-size: 0.85em; color: #555; }
.note { border-left: 4px solid #c90; background: #fff8e6; padding: 0.6em 1em; }
.note.failed { border-color: #c00; background: #fdecec; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em 0; font-size: 0.9em; }
caption { text-align: left; font-weight: bold; padding-bottom: 0.3em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; white-space: nowrap; }
td:last-child { white-space: normal; }
th { background: #f2f2f2; }
td:first-child, th:first-child { text-align: left; }
footer { margin-top: 3em; font-size: 0.8em; color: #666; }
)";

// Counts the images once everything has loaded and writes the result into the
// page, where a headless browser's DOM dump can read it.
constexpr const char* kImageCheck = R"(
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var ok = images.filter(function (i) { return i.complete && i.naturalWidth > 0; });
  var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                     .map(function (i) { return i.getAttribute('src'); });
  var el = document.getElementById('image-check');
  el.setAttribute('data-loaded', String(ok.length));
  el.setAttribute('data-total', String(images.length));
  el.textContent = 'images loaded: ' + ok.length + ' of ' + images.length +
                   (broken.length ? ' (broken: ' + broken.join(', ') + ')' : '');
});
)";

void table_html(std::string& h, const HtmlTable& t) {
  h += "<table>\n";
  if (!t.caption.empty()) h += "<caption>" + html_escape(t.caption) + "</caption>\n";
  h += "<tr>";
  for (const auto& c : t.header) h += "<th>" + html_escape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& row : t.rows) {
    h += "<tr>";
    for (const auto& c : row) h += "<td>" + html_escape(c) + "</td>";
    h += "</tr>\n";
  }
  h += "</table>\n";
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string render_html(const ReportPage& page) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>" + html_escape(page.title) + "</title>\n";
  h += "<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  h += "<h1>" + html_escape(page.title) + "</h1>\n";
  for (const auto& p : page.intro) h += "<p>" + html_escape(p) + "</p>\n";

  h += "<nav>";
  for (const auto& f : page.figures)
    h += "<a href=\"#" + html_escape(f.id) + "\">" + html_escape(f.id) + "</a>";
  h += "<a href=\"#tables\">tables</a><a href=\"#exports\">CSV exports</a></nav>\n";
  h += "<p id=\"image-check\" class=\"files\">images loaded: not checked (scripts off)</p>\n";

  for (const auto& f : page.figures) {
    h += "<h2 id=\"" + html_escape(f.id) + "\">" + html_escape(f.title) + "</h2>\n<figure>\n";
    if (f.png) {
      const std::string href = html_escape(f.svg ? *f.svg : *f.png);
      h += "<a href=\"" + href + "\"><img src=\"" + html_escape(*f.png) + "\" alt=\"" +
           html_escape(f.title) + "\"></a>\n";
    } else {
      h += std::string("<div class=\"note") + (f.failed ? " failed" : "") + "\">" +
           html_escape(f.note) + "</div>\n";
    }
    h += "<figcaption>" + html_escape(f.caption);
    if (f.png) {
      h += "<div class=\"files\">files: ";
      const std::pair<const char*, const std::optional<std::string>*> links[] = {
          {"PNG", &f.png}, {"SVG", &f.svg}, {"data", &f.data}, {"gnuplot script", &f.script}};
      bool first = true;
      for (const auto& [label, path] : links) {
        if (!*path) continue;
        h += std::string(first ? "" : " · ") + "<a href=\"" + html_escape(**path) + "\">" + label +
             "</a>";
        first = false;
      }
      h += "</div>";
    }
    h += "</figcaption>\n";
    for (const auto& t : f.tables) table_html(h, t);
    h += "</figure>\n";
  }

  h += "<h2 id=\"tables\">Tables</h2>\n";
  for (const auto& t : page.tables) table_html(h, t);

  h += "<h2 id=\"exports\">CSV exports of the store</h2>\n<ul>\n";
  for (const auto& l : page.csv_links) {
    h += "<li><a href=\"" + html_escape(l.href) + "\">" + html_escape(l.text) + "</a>";
    if (!l.detail.empty()) h += " — " + html_escape(l.detail);
    h += "</li>\n";
  }
  h += "</ul>\n";
  if (!page.footer.empty()) h += "<footer>" + html_escape(page.footer) + "</footer>\n";
  h += "<script>" + std::string(kImageCheck) + "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace windbob::reports
