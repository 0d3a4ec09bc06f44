// Panel widgets for the live mathematics: matrices in the slides' bracket
// layout, vectors, formulas with today's numbers, notes and warnings.
#pragma once

#include <glm/glm.hpp>
#include <initializer_list>
#include <string>

namespace ms::ui {

// Section title inside the Mathematics panel.
void heading(const char* text);
// A line of formula text (UTF-8: α, ·, ≡, ‖n‖, subscripts...). Wraps.
void formula(const std::string& text);
// A muted explanation line.
void note(const std::string& text);
// A line in the style's disabled colour (the status strip), wrapped as the others are.
void muted(const std::string& text);
// The height the wrapped lines above take for `text` in `width` (ImGui units).
float wrappedHeight(const std::string& text, float width);
// Where a widget's label goes, so that it is never clipped at any UI scale: beside the widget
// when it fits there (ImGui's place), else wrapped on its own line above, the widget then as
// wide as the panel. Returns the label to give the widget ("label##id", or "##id").
std::string fieldLabel(const std::string& label, const std::string& id);
// A checkbox whose label wraps beside it when the panel is narrow.
bool checkbox(const std::string& label, const std::string& id, bool* v);
// SameLine(), unless what comes next (`width` wide) does not fit there: then a new line.
void sameLineIfFits(float width);
// A button's width for its label (the part before "##").
float buttonWidth(const char* label);
// A highlighted warning (points at infinity, singular cases...).
void warning(const std::string& text);
// "A = (1.00, 2.00, 3.00, 1.00)".
void vector(const char* name, const glm::vec4& v, int decimals = 2);
void vector(const char* name, const glm::vec3& v, int decimals = 2);
// A matrix written as the slides do: rows between brackets, aligned columns.
// `highlight` (optional, row-major bits: bit r*4+c) paints those cells.
void matrix(const char* name, const glm::mat4& m, unsigned highlight = 0, int decimals = 2);
void matrix(const char* name, const glm::mat3& m, unsigned highlight = 0, int decimals = 2);
// A symbolic matrix (cells as text, row-major), e.g. the slide's "cos α".
void matrixSymbolic(const char* name, const char* const* cells, int rows, int cols);
// Formats a number with `decimals` digits for display; never prints "nan" or
// "-0.00". The decimal separator follows the language: 0.25 in English, 0,25 in
// French (machine-read text — metadata, --set — never goes through here).
std::string num(float v, int decimals = 2);
// "(1.00, 2.00, 3.00)": a vector as the slides write it; in French
// "(1,00 ; 2,00 ; 3,00)", as French mathematics writes it (integers, decimals = 0,
// keep the slides' "(1, 2, 3)").
std::string tuple(const glm::vec3& v, int decimals = 2);
std::string tuple(const glm::vec4& v, int decimals = 2);
// Any tuple of already formatted entries, with the same separators: list({num(x), "1"}).
std::string list(std::initializer_list<std::string> items);
// An angle held in radians, written in degrees as the slides do: "12.3°"; three of them as a
// tuple "(30.0°, 20.0°, 10.0°)". Radians come back to degrees here, on their way to the reader.
std::string degrees(float rad, int decimals = 1);
std::string degrees(const glm::vec3& rad, int decimals = 1);

}  // namespace ms::ui
