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
