// The teacher's class table (./run grade, exercises/grade.cpp): what one student got for one
// exercise, and the three ways of showing a class (terminal table, CSV, HTML page), written in
// exercises/grade_report.cpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "exercise/exercise.hpp"

namespace ms::grade {

// A cell of the table. Failing carries the named mistake's id ("" when none matched);
// Error means the checker itself could not give a verdict (its message says why).
enum class Verdict { Done, Failing, Todo, CompileError, Crashed, Timeout, Missing, Error };

struct Cell {
    Verdict verdict = Verdict::Error;
    std::string mistake;  // a known mistake of the exercise (checked against the registry)
    std::string message;  // compile error, crash, time-out: one line
};

struct Student {
    std::string name;            // the folder's name, as the table shows it
    std::filesystem::path dir;   // absolute
    std::vector<Cell> cells;     // one per graded exercise, in the course's order
};

struct ClassResult {
    std::uint32_t seed = 0;
    std::vector<const exercise::Exercise*> exercises;
    std::vector<Student> students;
};

// The CSV cell: done, failing:ID (failing when no mistake was named), todo, compile-error,
// crashed, timeout, missing, error.
std::string csvCell(const Cell& c);
// RFC 4180: one header row (student, then the exercises' ids), CRLF line ends, fields quoted
// when they hold a comma, a quote or a line break.
std::string csvText(const ClassResult& r);
// The aligned table for the terminal, then the mistakes named and the problems met.
std::string tableText(const ClassResult& r);
// One self-contained page (no external resource): the coloured table, each exercise's success
// rate, the most frequent mistakes with their names in the current language.
std::string htmlText(const ClassResult& r);

// Writes `text` to `path` through a temporary file in the same folder, flushed and renamed;
// throws RuntimeError naming the path and the cause, leaving no partial file.
void writeAtomic(const std::filesystem::path& path, const std::string& text);

}  // namespace ms::grade
