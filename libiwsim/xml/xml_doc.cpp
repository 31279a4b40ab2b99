// SPDX-License-Identifier: MIT
#include "iwxml/xml_doc.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>

#include <vector>


namespace iws {

bool parse_number(const char* s, double* out) {
  if (!s) return false;
  while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') ++s;
  const char* end = s + std::strlen(s);
  while (end > s && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r' || end[-1] == '\n')) --end;
  if (s < end && *s == '+') ++s;  // from_chars refuses a leading '+'
  if (s == end) return false;
  double v = 0;
  // from_chars: locale-independent, exact (correctly rounded), no hex without the flag.
  auto r = std::from_chars(s, end, v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != end) return false;
  if (!std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool XmlDoc::load_file(const char* path, iws_error* err) {
  source_ = path ? path : "(null)";
  struct stat st;
  if (!path || stat(path, &st) != 0) {
    iws_error_set(err, IWS_ERR_IO, "%s: cannot open: %s", source_.c_str(), std::strerror(errno));
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    iws_error_set(err, IWS_ERR_IO, "%s: is a directory", source_.c_str());
    return false;
  }
  if (!S_ISREG(st.st_mode)) {  // a FIFO or a device would block or never end
    iws_error_set(err, IWS_ERR_IO, "%s: is not a regular file", source_.c_str());
    return false;
  }
  if (st.st_size > (off_t)IWS_MAX_FILE_BYTES) {
    iws_error_set(err, IWS_ERR_LIMIT, "%s: file is %lld bytes, over the limit of %u bytes", source_.c_str(),
         (long long)st.st_size, IWS_MAX_FILE_BYTES);
    return false;
  }
  std::FILE* f = std::fopen(path, "rb");
  if (!f) {
    iws_error_set(err, IWS_ERR_IO, "%s: cannot open: %s", source_.c_str(), std::strerror(errno));
    return false;
  }
  text_.clear();
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text_.append(buf, n);
    if (text_.size() > IWS_MAX_FILE_BYTES) break;  // grew while we read
  }
  bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) {
    iws_error_set(err, IWS_ERR_IO, "%s: read error", source_.c_str());
    return false;
  }
  if (text_.size() > IWS_MAX_FILE_BYTES) {
    iws_error_set(err, IWS_ERR_LIMIT, "%s: file is over the limit of %u bytes", source_.c_str(),
         IWS_MAX_FILE_BYTES);
    return false;
  }
  return parse(err);
}

bool XmlDoc::load_buffer(const char* data, size_t len, const char* source, iws_error* err) {
  source_ = source ? source : "<buffer>";
  if (len > IWS_MAX_FILE_BYTES) {
    iws_error_set(err, IWS_ERR_LIMIT, "%s: %zu bytes, over the limit of %u bytes", source_.c_str(), len,
         IWS_MAX_FILE_BYTES);
    return false;
  }
  text_.assign(data ? data : "", data ? len : 0);
  return parse(err);
}

bool XmlDoc::parse(iws_error* err) {
  // An embedded NUL ends the document for pugixml; a datagram may carry a trailing one.
  size_t len = text_.size();
  size_t nul = text_.find('\0');
  if (nul != std::string::npos) {
    if (text_.find_first_not_of('\0', nul) != std::string::npos) {
      int line, col;
      line_col((ptrdiff_t)nul, &line, &col);
      iws_error_set(err, IWS_ERR_PARSE, "%s:%d:%d: NUL byte inside the document", source_.c_str(), line,
           col);
      return false;
    }
    len = nul;
  }
  unsigned opts = pugi::parse_default | pugi::parse_doctype;
  pugi::xml_parse_result r = doc_.load_buffer(text_.data(), len, opts, pugi::encoding_utf8);
  if (!r) {
    int line, col;
    line_col(r.offset, &line, &col);
    iws_error_set(err, IWS_ERR_PARSE, "%s:%d:%d: malformed XML: %s", source_.c_str(), line, col,
         r.description());
    return false;
  }
  for (pugi::xml_node n = doc_.first_child(); n; n = n.next_sibling()) {
    if (n.type() == pugi::node_doctype) {
      size_t at = text_.find("<!DOCTYPE");
      int line, col;
      line_col(at == std::string::npos ? 0 : (ptrdiff_t)at, &line, &col);
      iws_error_set(err, IWS_ERR_PARSE, "%s:%d:%d: DOCTYPE is not allowed (entities are never expanded)",
           source_.c_str(), line, col);
      return false;
    }
  }
  if (!doc_.document_element()) {
    iws_error_set(err, IWS_ERR_PARSE, "%s:1:1: no root element", source_.c_str());
    return false;
  }
  return no_duplicate_attributes(err);
}

bool XmlDoc::no_duplicate_attributes(iws_error* err) const {
  // pugixml keeps both copies of an attribute given twice and every lookup finds the first: a
  // file that says Width="28" Width="50" means nothing, so it is refused. Every element, without
  // recursion (nesting depth is the file's to choose), names sorted (no quadratic cost).
  std::vector<const char*> names;
  pugi::xml_node n = doc_.document_element();
  while (n) {
    names.clear();
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) names.push_back(a.name());
    if (names.size() > 1) {
      std::sort(names.begin(), names.end(), [](const char* a, const char* b) { return std::strcmp(a, b) < 0; });
      for (size_t i = 1; i < names.size(); ++i)
        if (!std::strcmp(names[i - 1], names[i])) {
          fail_at(err, IWS_ERR_PARSE, n, names[i], "<%s> has the attribute %s more than once",
                  n.name(), names[i]);
          return false;
        }
    }
    if (n.first_child()) {
      n = n.first_child();
      continue;
    }
    while (n && !n.next_sibling()) n = n.parent();
    if (n) n = n.next_sibling();
  }
  return true;
}

void XmlDoc::line_col(ptrdiff_t offset, int* line, int* col) const {
  if (offset < 0) offset = 0;
  if ((size_t)offset > text_.size()) offset = (ptrdiff_t)text_.size();
  int l = 1, c = 1;
  for (ptrdiff_t i = 0; i < offset; ++i) {
    unsigned char ch = (unsigned char)text_[(size_t)i];
    if (ch == '\n') {
      ++l;
      c = 1;
    } else if ((ch & 0xC0) != 0x80) {  // count characters, not UTF-8 continuation bytes
      ++c;
    }
  }
  *line = l;
  *col = c;
}

static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

ptrdiff_t XmlDoc::attr_offset(pugi::xml_node node, const char* attr) const {
  ptrdiff_t at = node.offset_debug();  // offset of the element's name
  if (at < 0 || (size_t)at >= text_.size()) return at;
  size_t i = (size_t)at, n = text_.size();
  while (i < n && !is_space(text_[i]) && text_[i] != '>' && text_[i] != '/') ++i;  // the name
  size_t alen = std::strlen(attr);
  while (i < n) {
    while (i < n && is_space(text_[i])) ++i;
    if (i >= n || text_[i] == '>' || text_[i] == '/') break;
    size_t name_at = i;
    while (i < n && !is_space(text_[i]) && text_[i] != '=' && text_[i] != '>') ++i;
    bool match = (i - name_at == alen) && text_.compare(name_at, alen, attr) == 0;
    if (match) return (ptrdiff_t)name_at;
    while (i < n && is_space(text_[i])) ++i;
    if (i < n && text_[i] == '=') ++i;
    while (i < n && is_space(text_[i])) ++i;
    if (i < n && (text_[i] == '"' || text_[i] == '\'')) {
      char q = text_[i++];
      while (i < n && text_[i] != q) ++i;
      ++i;
    }
  }
  return at - 1;
}

std::string XmlDoc::where(pugi::xml_node node, const char* attr) const {
  ptrdiff_t off = attr ? attr_offset(node, attr) : node.offset_debug() - 1;  // at '<'
  int line, col;
  line_col(off, &line, &col);
  char buf[64];
  std::snprintf(buf, sizeof buf, ":%d:%d", line, col);
  return source_ + buf;
}

bool XmlDoc::expect(pugi::xml_node node, const char* name, iws_error* err) const {
  if (std::strcmp(node.name(), name) == 0) return true;
  fail_at(err, IWS_ERR_PARSE, node, nullptr, "root element is <%s>, expected <%s>", node.name(), name);
  return false;
}

iws_status XmlDoc::fail_at(iws_error* err, iws_status st, pugi::xml_node node, const char* attr,
                           const char* fmt, ...) const {
  if (!err) return st;
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return iws_error_set(err, st, "%s: %s", where(node, attr).c_str(), msg);
}

bool XmlDoc::number(pugi::xml_node node, const char* name, bool required, double* out,
                    iws_error* err) const {
  pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    if (required)
      fail_at(err, IWS_ERR_VALUE, node, nullptr, "<%s> is missing the attribute %s", node.name(),
              name);
    return !required;
  }
  if (!parse_number(a.value(), out)) {
    fail_at(err, IWS_ERR_VALUE, node, name, "<%s> attribute %s=\"%s\" is not a finite number",
            node.name(), name, a.value());
    return false;
  }
  return true;
}

bool XmlDoc::integer(pugi::xml_node node, const char* name, bool required, int* out,
                     iws_error* err) const {
  double v = *out;
  if (!number(node, name, required, &v, err)) return false;
  if (!node.attribute(name)) return true;
  if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0) {
    fail_at(err, IWS_ERR_VALUE, node, name, "<%s> attribute %s=\"%s\" is not an integer",
            node.name(), name, node.attribute(name).value());
    return false;
  }
  *out = (int)v;
  return true;
}

pugi::xml_attribute XmlDoc::alias(pugi::xml_node node, const char* names, const char** used) {
  for (const char* n = names; *n; n += std::strlen(n) + 1) {
    pugi::xml_attribute a = node.attribute(n);
    if (a) {
      if (used) *used = n;
      return a;
    }
  }
  return pugi::xml_attribute();
}

}  // namespace iws
