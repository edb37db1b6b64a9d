#include "svg.hpp"

#include "layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dexcube::scenarios::figures {

std::string num(double x, int digits) {
  if (!std::isfinite(x)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || target < 1) return out;
  const double raw = (hi - lo) / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  // The finest of 1, 2, 5 or 10 times p that gives at most target + 1 intervals.
  double step = 10.0 * p;
  for (double m : {1.0, 2.0, 5.0}) {
    if ((hi - lo) / (m * p) <= target + 1) {
      step = m * p;
      break;
    }
  }
  // Integer multiples of the step, so that 0 is exactly 0.
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + step * 1e-9; k += 1.0) out.push_back(k * step);
  return out;
}

Frame equal_aspect_frame(double left, double top, double max_width, double max_height,
                         double xmin, double xmax, double ymin, double ymax) {
  const double scale = std::min(max_width / (xmax - xmin), max_height / (ymax - ymin));
  return Frame{left, top, (xmax - xmin) * scale, (ymax - ymin) * scale, xmin, xmax, ymin, ymax};
}

std::string diamond_points(double cx, double cy, double r) {
  return num(cx) + "," + num(cy - r) + " " + num(cx + r) + "," + num(cy) + " " + num(cx) + "," +
         num(cy + r) + " " + num(cx - r) + "," + num(cy);
}

Svg::Svg(double width, double height) : width_(width), height_(height) {}

namespace {

std::string with(std::string_view attrs) {
  std::string out;
  if (!attrs.empty()) out.append(" ").append(attrs);
  return out;
}

}  // namespace

void Svg::rect(double x, double y, double w, double h, std::string_view attrs) {
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" +
           num(h) + "\"" + with(attrs) + "/>\n";
}

void Svg::line(double x1, double y1, double x2, double y2, std::string_view attrs) {
  body_ += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
           num(y2) + "\"" + with(attrs) + "/>\n";
}

void Svg::circle(double cx, double cy, double r, std::string_view attrs) {
  body_ += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(r) + "\"" +
           with(attrs) + "/>\n";
}

void Svg::ellipse(double cx, double cy, double rx, double ry, double degrees,
                  std::string_view attrs) {
  body_ += "<ellipse cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" rx=\"" + num(rx) + "\" ry=\"" +
           num(ry) + "\"";
  if (degrees != 0.0) {
    body_ += " transform=\"rotate(" + num(degrees, 3) + " " + num(cx) + " " + num(cy) + ")\"";
  }
  body_ += with(attrs) + "/>\n";
}

void Svg::text(double x, double y, std::string_view content, std::string_view attrs) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + with(attrs) + ">" +
           xml_escape(content) + "</text>\n";
}

void Svg::polygon(std::string_view points, std::string_view attrs) {
  body_ += "<polygon points=\"" + std::string(points) + "\"" + with(attrs) + "/>\n";
}

void Svg::polyline(std::string_view points, std::string_view attrs) {
  body_ += "<polyline points=\"" + std::string(points) + "\"" + with(attrs) + "/>\n";
}

void Svg::comment(std::string_view content) {
  std::string safe(content);
  // "--" may not appear inside an XML comment.
  for (std::size_t i; (i = safe.find("--")) != std::string::npos;) safe.replace(i, 2, "- -");
  body_ += "<!-- " + safe + " -->\n";
}

void Svg::open_group(std::string_view attrs) {
  body_ += "<g" + with(attrs) + ">\n";
  ++open_groups_;
}

void Svg::close_group() {
  if (open_groups_ == 0) throw std::logic_error("Svg::close_group: no open group");
  body_ += "</g>\n";
  --open_groups_;
}

void Svg::clip_to(const Frame& f, std::string_view id) {
  body_ += "<defs><clipPath id=\"" + xml_escape(id) + "\"><rect x=\"" + num(f.left) + "\" y=\"" +
           num(f.top) + "\" width=\"" + num(f.width) + "\" height=\"" + num(f.height) +
           "\"/></clipPath></defs>\n";
}

void Svg::axes(const Frame& f, std::string_view xlabel, std::string_view ylabel) {
  open_group(R"(class="axes" stroke="#222" stroke-width="1" fill="none")");
  rect(f.left, f.top, f.width, f.height);
  const double tick = 5.0;
  const auto xt = nice_ticks(f.xmin, f.xmax, std::max(2, static_cast<int>(f.width / 70)));
  const auto yt = nice_ticks(f.ymin, f.ymax, std::max(2, static_cast<int>(f.height / 50)));
  for (double x : xt) line(f.px(x), f.top + f.height, f.px(x), f.top + f.height + tick);
  for (double y : yt) line(f.left - tick, f.py(y), f.left, f.py(y));
  close_group();
  open_group(R"(class="ticks" font-family="sans-serif" font-size="11" fill="#222")");
  // Enough decimals to tell neighbouring ticks apart.
  const auto decimals = [](const std::vector<double>& t) {
    if (t.size() < 2) return 2;
    return std::clamp(static_cast<int>(std::ceil(-std::log10(t[1] - t[0]) + 1e-9)), 0, 6);
  };
  // Every label of an axis with the same number of decimals ("0.0005",
  // "0.0010", not "0.001"), as a reader compares them.
  const int dx = decimals(xt), dy = decimals(yt);
  const auto fixed = [](double v, int d) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", d, std::abs(v) < 1e-12 ? 0.0 : v);
    return std::string(buf);
  };
  for (double x : xt) {
    text(f.px(x), f.top + f.height + tick + 12, fixed(x, dx), R"(text-anchor="middle")");
  }
  double widest = 0.0;
  for (double y : yt) {
    const std::string label = fixed(y, dy);
    const PixelBox b = text_box(f.left - tick - 3, f.py(y) + 4, label, 11, Anchor::End);
    widest = std::max(widest, b.x1 - b.x0);
    text(f.left - tick - 3, f.py(y) + 4, label, R"(text-anchor="end")");
  }
  close_group();
  open_group(R"(class="axis-labels" font-family="sans-serif" font-size="13" fill="#222")");
  text(f.left + f.width / 2, f.top + f.height + 38, xlabel, R"(text-anchor="middle")");
  // The y label turned upright, its descent (0.25 em) clear of the widest
  // tick label.
  const double lx = f.left - tick - 3 - widest - 6 - 0.25 * 13, ly = f.top + f.height / 2;
  text(lx, ly, ylabel,
       "text-anchor=\"middle\" transform=\"rotate(-90 " + num(lx) + " " + num(ly) + ")\"");
  close_group();
}

double Svg::legend_width(const std::vector<LegendEntry>& entries) {
  // About 6.6 pixels a character at font-size 12 in a sans-serif face
  // (UTF-8 bytes, so a little more for Greek letters).
  std::size_t longest = 0;
  for (const LegendEntry& e : entries) longest = std::max(longest, e.label.size());
  return std::max(120.0, 44.0 + 6.6 * static_cast<double>(longest));
}

void Svg::legend(double x, double y, const std::vector<LegendEntry>& entries) {
  const double row = 20.0;
  open_group(R"(class="legend" font-family="sans-serif" font-size="12" fill="#222")");
  rect(x, y, legend_width(entries), row * static_cast<double>(entries.size()) + 10,
       R"(fill="white" fill-opacity="0.9" stroke="#888")");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = y + 15 + row * static_cast<double>(i);
    const std::string c = xml_escape(e.colour);
    const auto stroke = [&e, &c](double default_width, std::string_view default_dash) {
      const std::string dash = e.dash.empty() ? std::string(default_dash) : e.dash;
      return "stroke=\"" + c + "\" stroke-width=\"" + num(e.stroke_width > 0 ? e.stroke_width : default_width) +
             "\"" + (dash.empty() ? std::string() : " stroke-dasharray=\"" + xml_escape(dash) + "\"");
    };
    switch (e.symbol) {
      case LegendEntry::Symbol::Fill:
        rect(x + 8, cy - 6, 18, 12, "fill=\"" + c + "\" stroke=\"#666\" stroke-width=\"0.5\"");
        break;
      case LegendEntry::Symbol::Line:
        line(x + 8, cy, x + 26, cy, stroke(2, ""));
        break;
      case LegendEntry::Symbol::DashedLine:
        line(x + 8, cy, x + 26, cy, stroke(1.5, "4 3"));
        break;
      case LegendEntry::Symbol::Outline:
        rect(x + 9, cy - 6, 16, 12, "fill=\"none\" " + stroke(2, ""));
        break;
      case LegendEntry::Symbol::Diamond:
        polygon(diamond_points(x + 17, cy, 6), "fill=\"" + c + "\" stroke=\"#000\" stroke-width=\"1\"");
        break;
      case LegendEntry::Symbol::Cross:
        line(x + 11, cy, x + 23, cy, "stroke=\"" + c + "\" stroke-width=\"2\"");
        line(x + 17, cy - 6, x + 17, cy + 6, "stroke=\"" + c + "\" stroke-width=\"2\"");
        break;
      case LegendEntry::Symbol::Marker:
        circle(x + 17, cy, 4, "fill=\"" + c + "\"");
        break;
      case LegendEntry::Symbol::Ring:
        circle(x + 17, cy, 6, "fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.8\"");
        break;
      case LegendEntry::Symbol::Bar:
        // As the sweep draws its brackets: a bar with a cap at each end.
        line(x + 17, cy - 7, x + 17, cy + 7, "stroke=\"" + c + "\" stroke-width=\"2\"");
        line(x + 12, cy - 7, x + 22, cy - 7, "stroke=\"" + c + "\" stroke-width=\"2\"");
        line(x + 12, cy + 7, x + 22, cy + 7, "stroke=\"" + c + "\" stroke-width=\"2\"");
        break;
    }
    text(x + 34, cy + 4, e.label);
  }
  close_group();
}

std::string Svg::str() const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width_) +
         "\" height=\"" + num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
         "\">\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + num(width_) + "\" height=\"" + num(height_) +
         "\" fill=\"white\"/>\n";
  out += body_;
  for (int i = 0; i < open_groups_; ++i) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace dexcube::scenarios::figures
