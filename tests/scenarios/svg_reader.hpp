// A tiny XML reader for the figure tests: enough to prove that an SVG is
// well formed and to find its elements by name and by the class of an
// enclosing group.
#pragma once

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace svg_reader {

struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<std::string> ancestors_class;  // the class of every enclosing element, outermost first
  std::string text;                          // character data directly inside
  // The attributes of the enclosing elements, the innermost winning
  // (font-size, text-anchor, fill of a group apply to its children).
  std::map<std::string, std::string> inherited;
};

inline bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.';
}

// Throws std::runtime_error at the first violation: unbalanced or crossed
// tags, unquoted or repeated attributes, a raw '<' or '&' in text, more
// than one root, text outside the root.
inline std::vector<Element> parse_xml(const std::string& s) {
  std::vector<Element> out;
  std::vector<std::size_t> open;  // indices into out
  std::size_t i = 0, roots = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("XML at offset " + std::to_string(i) + ": " + what);
  };
  const auto check_text = [&](const std::string& t) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '<') fail("raw < in text");
      if (t[k] == '&') {
        const auto semi = t.find(';', k);
        if (semi == std::string::npos) fail("unterminated entity");
        const std::string e = t.substr(k + 1, semi - k - 1);
        if (e != "amp" && e != "lt" && e != "gt" && e != "quot" && e != "apos" && e.rfind('#', 0) != 0) {
          fail("unknown entity &" + e + ";");
        }
      }
    }
  };
  while (i < s.size()) {
    if (s[i] != '<') {
      const auto next = s.find('<', i);
      const std::string t = s.substr(i, next == std::string::npos ? std::string::npos : next - i);
      check_text(t);
      if (open.empty() && t.find_first_not_of(" \n\r\t") != std::string::npos) fail("text outside the root");
      if (!open.empty()) out[open.back()].text += t;
      i = next == std::string::npos ? s.size() : next;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const auto end = s.find("-->", i + 4);
      if (end == std::string::npos) fail("unterminated comment");
      if (s.substr(i + 4, end - i - 4).find("--") != std::string::npos) fail("-- inside a comment");
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0) {
      if (i != 0) fail("processing instruction not at the start");
      const auto end = s.find("?>", i);
      if (end == std::string::npos) fail("unterminated declaration");
      i = end + 2;
      continue;
    }
    if (s.compare(i, 2, "</") == 0) {
      std::size_t k = i + 2;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string name = s.substr(i + 2, k - i - 2);
      if (k >= s.size() || s[k] != '>') fail("bad end tag");
      if (open.empty() || out[open.back()].name != name) fail("end tag </" + name + "> does not match");
      open.pop_back();
      i = k + 1;
      continue;
    }
    std::size_t k = i + 1;
    while (k < s.size() && name_char(s[k])) ++k;
    Element e;
    e.name = s.substr(i + 1, k - i - 1);
    if (e.name.empty()) fail("empty tag name");
    for (std::size_t p : open) {
      const auto c = out[p].attrs.find("class");
      e.ancestors_class.push_back(c == out[p].attrs.end() ? "" : c->second);
      for (const auto& [k, v] : out[p].attrs) e.inherited[k] = v;
    }
    bool self_closing = false;
    while (true) {
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size()) fail("unterminated tag");
      if (s[k] == '>') {
        ++k;
        break;
      }
      if (s.compare(k, 2, "/>") == 0) {
        self_closing = true;
        k += 2;
        break;
      }
      const std::size_t a = k;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string attr = s.substr(a, k - a);
      if (attr.empty() || k >= s.size() || s[k] != '=') fail("bad attribute in <" + e.name + ">");
      ++k;
      if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) fail("unquoted attribute " + attr);
      const char q = s[k];
      const auto end = s.find(q, k + 1);
      if (end == std::string::npos) fail("unterminated attribute");
      const std::string value = s.substr(k + 1, end - k - 1);
      check_text(value);
      if (!e.attrs.emplace(attr, value).second) fail("repeated attribute " + attr);
      k = end + 1;
    }
    if (open.empty()) {
      if (++roots > 1) fail("more than one root element");
    }
    out.push_back(std::move(e));
    if (!self_closing) open.push_back(out.size() - 1);
    i = k;
  }
  if (!open.empty()) throw std::runtime_error("XML: <" + out[open.back()].name + "> is never closed");
  if (roots != 1) throw std::runtime_error("XML: no root element");
  return out;
}

inline bool inside_class(const Element& e, const std::string& cls) {
  return std::find(e.ancestors_class.begin(), e.ancestors_class.end(), cls) != e.ancestors_class.end();
}

inline std::size_t count(const std::vector<Element>& xs, const std::string& name, const std::string& cls) {
  return static_cast<std::size_t>(std::count_if(xs.begin(), xs.end(), [&](const Element& e) {
    return e.name == name && inside_class(e, cls);
  }));
}

inline const Element* find_class(const std::vector<Element>& xs, const std::string& cls) {
  for (const Element& e : xs) {
    const auto c = e.attrs.find("class");
    if (c != e.attrs.end() && c->second == cls) return &e;
  }
  return nullptr;
}

inline double attr(const Element& e, const std::string& name) { return std::stod(e.attrs.at(name)); }

}  // namespace svg_reader

namespace svg_reader {

// The attribute `name` of e, else of its innermost ancestor holding it,
// else `fallback`.
inline std::string style(const Element& e, const std::string& name, const std::string& fallback = "") {
  if (const auto a = e.attrs.find(name); a != e.attrs.end()) return a->second;
  if (const auto a = e.inherited.find(name); a != e.inherited.end()) return a->second;
  return fallback;
}

// Character data with the five XML entities turned back into characters.
inline std::string unescaped(const std::string& t) {
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '&') {
      out += t[i];
      continue;
    }
    const std::size_t semi = t.find(';', i);
    const std::string e = t.substr(i + 1, semi - i - 1);
    out += e == "amp" ? "&" : e == "lt" ? "<" : e == "gt" ? ">" : e == "quot" ? "\"" : "'";
    i = semi;
  }
  return out;
}

}  // namespace svg_reader
