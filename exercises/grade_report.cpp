// The class table's three forms (exercises/grade.hpp): the terminal's, the CSV, the HTML page.
#include "grade.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <map>

#include "core/errors.hpp"
#include "core/language.hpp"

namespace ms::grade {

using exercise::Exercise;
using i18n::format;

namespace {

// A student's folder name or a checker's message, shown on one line: no control character
// (an escape sequence in a folder's name must not repaint the teacher's terminal).
std::string printable(const std::string& s) {
    std::string r;
    for (char c : s) r += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    return r;
}

std::size_t width(const std::string& s) {  // UTF-8 code points: ✓, ✗, · and accents are one column each
    return static_cast<std::size_t>(
        std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string pad(const std::string& s, std::size_t w) { return s + std::string(w > width(s) ? w - width(s) : 0, ' '); }

std::string tableCell(const Cell& c) {
    switch (c.verdict) {
        case Verdict::Done: return "✓";
        case Verdict::Failing: return c.mistake.empty() ? _("✗ failing") : "✗ " + c.mistake;
        case Verdict::Todo: return "·";
        case Verdict::CompileError: return _("✗ compile");
        case Verdict::Crashed: return _("✗ crash");
        case Verdict::Timeout: return _("✗ time");
        case Verdict::Missing: return _("✗ missing");
        case Verdict::Error: return _("✗ error");
    }
    return "?";
}

const exercise::Mistake* mistakeOf(const Exercise& ex, const std::string& id) {
    for (const exercise::Mistake& m : ex.mistakes)
        if (id == m.id) return &m;
    return nullptr;
}

int doneCount(const ClassResult& r, std::size_t exercise) {
    int n = 0;
    for (const Student& s : r.students) n += s.cells[exercise].verdict == Verdict::Done;
    return n;
}

// The named mistakes, most frequent first: (exercise index, mistake id) -> the students who made it.
std::vector<std::pair<std::pair<std::size_t, std::string>, std::vector<std::string>>> mistakes(const ClassResult& r) {
    std::map<std::pair<std::size_t, std::string>, std::vector<std::string>> by;
    for (const Student& s : r.students)
        for (std::size_t e = 0; e < r.exercises.size(); ++e)
            if (s.cells[e].verdict == Verdict::Failing && !s.cells[e].mistake.empty())
                by[{e, s.cells[e].mistake}].push_back(s.name);
    std::vector<std::pair<std::pair<std::size_t, std::string>, std::vector<std::string>>> list(by.begin(), by.end());
    std::stable_sort(list.begin(), list.end(),
                     [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
    return list;
}

bool isProblem(const Cell& c) {
    return c.verdict == Verdict::CompileError || c.verdict == Verdict::Crashed || c.verdict == Verdict::Timeout ||
           c.verdict == Verdict::Missing || c.verdict == Verdict::Error;
}

std::string percent(int done, std::size_t of) {
    return format(_("{1}%"), {std::to_string(of == 0 ? 0 : static_cast<int>(100.0 * done / double(of) + 0.5))});
}

std::string html(const std::string& s) {
    std::string r;
    for (char c : printable(s)) {
        switch (c) {
            case '&': r += "&amp;"; break;
            case '<': r += "&lt;"; break;
            case '>': r += "&gt;"; break;
            case '"': r += "&quot;"; break;
            case '\'': r += "&#39;"; break;
            default: r += c;
        }
    }
    return r;
}

// An id that may break after its '_' and '-' (a class of 30 exercises fits a screen's width).
std::string breakable(const std::string& id) {
    std::string r;
    for (char c : html(id)) r += (c == '_' || c == '-') ? std::string(1, c) + "<wbr>" : std::string(1, c);
    return r;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string r = "\"";
    for (char c : s) r += c == '"' ? std::string("\"\"") : std::string(1, c);
    return r + "\"";
}

}  // namespace

std::string csvCell(const Cell& c) {
    switch (c.verdict) {
        case Verdict::Done: return "done";
        case Verdict::Failing: return c.mistake.empty() ? "failing" : "failing:" + c.mistake;
        case Verdict::Todo: return "todo";
        case Verdict::CompileError: return "compile-error";
        case Verdict::Crashed: return "crashed";
        case Verdict::Timeout: return "timeout";
        case Verdict::Missing: return "missing";
        case Verdict::Error: return "error";
    }
    return "error";
}

std::string csvText(const ClassResult& r) {
    std::string out = "student";
    for (const Exercise* ex : r.exercises) out += std::string(",") + ex->id;
    out += "\r\n";
    for (const Student& s : r.students) {
        out += csvField(s.name);
        for (const Cell& c : s.cells) out += "," + csvCell(c);
        out += "\r\n";
    }
    return out;
}

std::string tableText(const ClassResult& r) {
    const std::size_t n = r.exercises.size();
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> head = {_("student")};
    for (const Exercise* ex : r.exercises) head.push_back(ex->id);
    head.push_back(_("done"));
    rows.push_back(head);
    for (const Student& s : r.students) {
        std::vector<std::string> row = {printable(s.name)};
        int done = 0;
        for (const Cell& c : s.cells) row.push_back(tableCell(c)), done += c.verdict == Verdict::Done;
        row.push_back(std::to_string(done) + "/" + std::to_string(n));
        rows.push_back(row);
    }
    std::vector<std::string> rate = {_("success")};
    for (std::size_t e = 0; e < n; ++e)
        rate.push_back(std::to_string(doneCount(r, e)) + "/" + std::to_string(r.students.size()));
    rate.push_back("");
    rows.push_back(rate);
    std::vector<std::size_t> w(n + 2, 0);
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size(); ++c) w[c] = std::max(w[c], width(row[c]));

    std::string out = format(_("Class table (seed {1}): students: {2}, exercises: {3}"),
                             {std::to_string(r.seed), std::to_string(r.students.size()), std::to_string(n)}) + "\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        std::string line;
        for (std::size_t c = 0; c < rows[i].size(); ++c)
            line += (c ? "  " : "") + pad(rows[i][c], c + 1 < rows[i].size() ? w[c] : 0);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line + "\n";
    }
    out += _("✓ done   · to do   ✗ ID: the named mistake (below)   ✗ compile: does not compile   ✗ crash: crashed   ✗ "
             "time: too long") +
           std::string("\n");
    auto named = mistakes(r);
    if (!named.empty()) {
        out += "\n" + std::string(_("Mistakes named, the most frequent first:")) + "\n";
        for (const auto& [key, who] : named) {
            const Exercise& ex = *r.exercises[key.first];
            const exercise::Mistake* m = mistakeOf(ex, key.second);
            std::string names;
            for (const std::string& s : who) names += (names.empty() ? "" : ", ") + printable(s);
            out += "  " +
                   format(_("{1}× {2}:{3}  {4} ({5})"),
                          {std::to_string(who.size()), ex.id, key.second, m ? _(m->name) : "", names}) +
                   "\n";
        }
    }
    bool header = false;
    for (const Student& s : r.students)
        for (std::size_t e = 0; e < n; ++e)
            if (isProblem(s.cells[e])) {
                if (!header) out += "\n" + std::string(_("Problems:")) + "\n", header = true;
                out +=
                    "  " +
                    format(_("{1}, {2}: {3}"), {printable(s.name), r.exercises[e]->id, printable(s.cells[e].message)}) +
                    "\n";
            }
    return out;
}

std::string htmlText(const ClassResult& r) {
    const std::size_t n = r.exercises.size();
    std::string o;
    o +=
        std::string("<!DOCTYPE html>\n<html lang=\"") + i18n::code(i18n::current()) +
        "\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html(_("Class table")) +
        "</title>\n<style>\n"
        "body{font-family:\"DejaVu Sans\",\"Segoe UI\",Arial,sans-serif;margin:32px;color:#1d2430;background:#f5f6f8}\n"
        "h1{font-size:26px;margin:0 0 4px}h2{font-size:19px;margin:32px 0 "
        "10px}.meta{color:#5b6575;margin-bottom:22px}\n"
        "table{border-collapse:collapse;background:#fff;box-shadow:0 1px 4px rgba(0,0,0,.12)}\n"
        "th,td{padding:6px 7px;border:1px solid #e2e6ec;text-align:center;font-size:13px}\n"
        ".scroll{overflow-x:auto;padding-bottom:4px}table.grades th,table.grades td{min-width:42px}\n"
        "table.grades .student{position:sticky;left:0;z-index:1;white-space:nowrap}table.grades "
        "td.student{background:#fff}\n"
        "thead th{background:#2b3445;color:#fff;font-weight:600}thead tr.chapters "
        "th{background:#1d2430;color:#b9c3d1;font-weight:400;font-size:12px}\n"
        "th.student,td.student{text-align:left;font-weight:600}td.total{font-weight:600;background:#f0f3f7;white-space:"
        "nowrap}\n"
        "td.done{background:#d5f2dc;color:#17602a}td.failing{background:#fdd8d8;color:#9b1c1c}td.todo{color:#98a1b0}\n"
        "td.compile-error{background:#ffe4b8;color:#8a4b00}td.crashed{background:#ead9ff;color:#5b21b6}\n"
        "td.timeout{background:#fde9a0;color:#7a4a00}td.missing,td.error{background:#e4e7eb;color:#374151}\n"
        "tr.rate td,table.grades tr.rate "
        "td.student{background:#f0f3f7;font-weight:600}.bar{height:6px;background:#dfe3ea;border-radius:3px;margin-top:"
        "5px;min-width:60px}\n"
        ".bar span{display:block;height:100%;background:#2e9d5b;border-radius:3px}\n"
        "table.mistakes td{text-align:left}table.mistakes "
        "td.count{text-align:right;font-weight:600}code{font-size:13px}\n"
        ".legend span{display:inline-block;padding:3px 9px;margin:0 6px 6px 0;border-radius:4px;font-size:13px}\n"
        "</style>\n</head>\n<body>\n";
    o += "<h1>" + html(_("Class table")) + "</h1>\n<div class=\"meta\">" +
         html(format(_("Seed {1} · students: {2} · exercises: {3}"),
                     {std::to_string(r.seed), std::to_string(r.students.size()), std::to_string(n)})) +
         "</div>\n";
    // The chapters over the exercises, then one row per student, then the success rates.
    o += "<div class=\"scroll\"><table class=\"grades\">\n<thead>\n<tr class=\"chapters\"><th class=\"student\"></th>";
    for (std::size_t e = 0; e < n;) {
        std::size_t span = 1;
        while (e + span < n && std::string(r.exercises[e + span]->chapter) == r.exercises[e]->chapter) ++span;
        o += "<th colspan=\"" + std::to_string(span) + "\">" + html(r.exercises[e]->chapter) + "</th>";
        e += span;
    }
    o += "<th></th></tr>\n<tr><th class=\"student\">" + html(_("student")) + "</th>";
    for (const Exercise* ex : r.exercises)
        o += "<th title=\"" + html(_(ex->title)) + "\">" + breakable(ex->id) + "</th>";
    o += "<th>" + html(_("done")) + "</th></tr>\n</thead>\n<tbody>\n";
    for (const Student& s : r.students) {
        o += "<tr><td class=\"student\">" + html(s.name) + "</td>";
        int done = 0;
        for (std::size_t e = 0; e < n; ++e) {
            const Cell& c = s.cells[e];
            done += c.verdict == Verdict::Done;
            std::string cls = csvCell(c).substr(0, csvCell(c).find(':'));
            std::string title = c.message;
            if (const exercise::Mistake* m =
                    c.verdict == Verdict::Failing ? mistakeOf(*r.exercises[e], c.mistake) : nullptr)
                title = _(m->name);
            o += "<td class=\"" + cls + "\"" + (title.empty() ? "" : " title=\"" + html(title) + "\"") + ">" +
                 breakable(tableCell(c)) + "</td>";
        }
        o += "<td class=\"total\">" + std::to_string(done) + "/" + std::to_string(n) + "</td></tr>\n";
    }
    o += "<tr class=\"rate\"><td class=\"student\">" + html(_("success")) + "</td>";
    for (std::size_t e = 0; e < n; ++e) {
        int done = doneCount(r, e);
        int pct = r.students.empty() ? 0 : static_cast<int>(100.0 * done / double(r.students.size()) + 0.5);
        o += "<td>" + html(percent(done, r.students.size())) +
             "<div class=\"bar\"><span style=\"width:" + std::to_string(pct) + "%\"></span></div></td>";
    }
    o += "<td></td></tr>\n</tbody>\n</table></div>\n";
    o += "<p class=\"legend\"><span class=\"done\" style=\"background:#d5f2dc\">✓ " + html(_("done")) +
         "</span><span style=\"background:#fdd8d8\">✗ " + html(_("a named mistake")) +
         "</span><span style=\"background:#fff;color:#98a1b0\">· " + html(_("to do")) +
         "</span><span style=\"background:#ffe4b8\">" + html(_("✗ compile")) + " — " + html(_("does not compile")) +
         "</span><span style=\"background:#ead9ff\">" + html(_("✗ crash")) + " — " + html(_("the code crashed")) +
         "</span><span style=\"background:#fde9a0\">" + html(_("✗ time")) + " — " + html(_("took too long")) +
         "</span></p>\n";

    auto named = mistakes(r);
    o += "<h2>" + html(_("The most frequent mistakes")) + "</h2>\n";
    if (named.empty()) o += "<p>" + html(_("No named mistake.")) + "</p>\n";
    else {
        o += "<table class=\"mistakes\">\n<thead><tr><th>" + html(_("count")) + "</th><th>" + html(_("exercise")) +
             "</th><th>" + html(_("mistake")) + "</th><th>" + html(_("who")) + "</th></tr></thead>\n<tbody>\n";
        for (const auto& [key, who] : named) {
            const Exercise& ex = *r.exercises[key.first];
            const exercise::Mistake* m = mistakeOf(ex, key.second);
            std::string names;
            for (const std::string& s : who) names += (names.empty() ? "" : ", ") + s;
            o += "<tr><td class=\"count\">" + std::to_string(who.size()) + "</td><td>" + html(ex.id) +
                 "</td><td><code>" + html(key.second) + "</code> — " + html(m ? _(m->name) : "") + "</td><td>" +
                 html(names) + "</td></tr>\n";
        }
        o += "</tbody>\n</table>\n";
    }
    std::string problems;
    for (const Student& s : r.students)
        for (std::size_t e = 0; e < n; ++e)
            if (isProblem(s.cells[e]))
                problems += "<li>" +
                            format(_("{1}, {2}: {3}"), {"<b>" + html(s.name) + "</b>", html(r.exercises[e]->id),
                                                        "<code>" + html(s.cells[e].message) + "</code>"}) +
                            "</li>\n";
    if (!problems.empty()) o += "<h2>" + html(_("Problems")) + "</h2>\n<ul>\n" + problems + "</ul>\n";
    o += "</body>\n</html>\n";
    return o;
}

void writeAtomic(const std::filesystem::path& path, const std::string& text) {
    const std::string target = std::filesystem::absolute(path).string();
    std::string tmp = target + ".XXXXXX";
    int fd = ::mkstemp(tmp.data());
    if (fd < 0) throw RuntimeError(format(_("cannot write {1}: {2}"), {path.string(), std::strerror(errno)}));
    const char* p = text.data();
    std::size_t left = text.size();
    int err = 0;
    while (left > 0 && !err) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) err = n < 0 ? errno : ENOSPC;
        else p += n, left -= static_cast<std::size_t>(n);
    }
    const mode_t mask = ::umask(0);  // mkstemp makes 0600: give the file the mode a plain open would
    ::umask(mask);
    if (!err && ::fchmod(fd, 0666 & ~mask) != 0) err = errno;
    if (!err && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && !err) err = errno;
    if (!err && ::rename(tmp.c_str(), target.c_str()) != 0) err = errno;
    if (err) {
        ::unlink(tmp.c_str());
        throw RuntimeError(format(_("cannot write {1}: {2}"), {path.string(), std::strerror(err)}));
    }
}

}  // namespace ms::grade
