// SPDX-License-Identifier: MIT
// A parsed XML document with positions: every error names FILE:LINE:COL.
//
// pugixml does the parsing (a well-kept, small, fast DOM parser; Debian's libpugixml-dev). This
// wrapper adds what the project's contract needs on top: a size limit checked before reading, a
// refusal of DOCTYPE (so entities are never expanded), line:column positions for elements and
// attributes, and strict number conversion (trimmed, finite, whole value consumed).
#pragma once
#include <pugixml.hpp>
#include <string>

#include "iwsim/base.h"

namespace iws {

class XmlDoc {
 public:
  // Reads and parses a file; false with err filled ("FILE:LINE:COL: ...") on any failure.
  bool load_file(const char* path, iws_error* err);
  // Parses a buffer; `source` names it in messages.
  bool load_buffer(const char* data, size_t len, const char* source, iws_error* err);

  pugi::xml_node root() const { return doc_.document_element(); }
  const std::string& source() const { return source_; }

  // "FILE:LINE:COL" of an element, or of one of its attributes when `attr` is given.
  std::string where(pugi::xml_node node, const char* attr = nullptr) const;
  // Fills err with "WHERE: message" and returns the status.
  iws_status fail_at(iws_error* err, iws_status st, pugi::xml_node node, const char* attr,
                     const char* fmt, ...) const
#if defined(__GNUC__)
      __attribute__((format(printf, 6, 7)))
#endif
      ;

  // True when the element is <name>; else err says "root element is <X>, expected <name>".
  bool expect(pugi::xml_node node, const char* name, iws_error* err) const;

  // Number attributes. `required` fails when missing; optional ones keep *out when missing.
  // The value is trimmed; it must be a finite decimal number consumed whole.
  bool number(pugi::xml_node node, const char* name, bool required, double* out,
              iws_error* err) const;
  bool integer(pugi::xml_node node, const char* name, bool required, int* out,
               iws_error* err) const;
  // The first present attribute of a NUL-separated list of aliases ("Height\0Heigth\0").
  static pugi::xml_attribute alias(pugi::xml_node node, const char* names, const char** used);

 private:
  bool parse(iws_error* err);
  bool no_duplicate_attributes(iws_error* err) const;
  void line_col(ptrdiff_t offset, int* line, int* col) const;
  ptrdiff_t attr_offset(pugi::xml_node node, const char* attr) const;

  std::string source_;
  std::string text_;  // the original bytes, for positions
  pugi::xml_document doc_;
};

// Parses a whole trimmed string as a finite double (C locale); false otherwise.
bool parse_number(const char* s, double* out);

}  // namespace iws
