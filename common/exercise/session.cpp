#include "exercise/session.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>
#include <imgui.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/colour.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "gl/program.hpp"
#include "math/course.hpp"
#include "ui/theme_style.hpp"
#include "ui/widgets.hpp"
#include "core/config.hpp"

namespace fs = std::filesystem;

namespace ms::exercise {

namespace {

const Exercise& lookUp(const std::string& name, const std::string& demoId) {
    const Exercise* ex = find(name);
    std::string names, here;
    for (const Exercise* e : all()) {
        names += std::string(names.empty() ? "" : ", ") + e->id;
        if (demoId == e->demo) here += std::string(here.empty() ? "" : ", ") + e->id;
    }
    if (!ex) throw UsageError(i18n::format(_("--exercise: no exercise named \"{1}\" (allowed: {2})"), {name, names}));
    if (demoId != ex->demo)
        throw UsageError(
            i18n::format(_("--exercise: {1} is shown by the {2} demo (allowed here: {3})"), {name, ex->demo, here}));
    return *ex;
}

fs::path workFolder() {
    const char* env = std::getenv("MATHSYNTH_EXERCISES");
    return env && *env ? fs::path(env) : fs::path(config::defaultWorkFolder());
}

// The verdict's colour (chosen on the dark panel) kept at 7:1 on the theme's panel.
void wrapped(const ImVec4& colour, const std::string& text) {
    const glm::vec3 readable = colour::withContrast({colour.x, colour.y, colour.z}, ui::currentTheme().panelBg, 7.0);
    ImGui::PushStyleColor(ImGuiCol_Text, ui::imColour(readable));
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

fs::file_time_type stampOf(const fs::path& p) {
    std::error_code ec;
    auto t = fs::last_write_time(p, ec);
    return ec ? fs::file_time_type::min() : t;
}

std::string field(const std::string& json, const std::string& key) {
    std::smatch m;
    std::regex re("\"" + key + "\": \"((\\\\.|[^\"\\\\])*)\"");
    if (!std::regex_search(json, m, re)) return "";
    std::string v = m[1].str(), out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i] == '\\' && i + 1 < v.size()) {
            ++i;
            out += v[i] == 'n' ? '\n' : v[i];
        } else {
            out += v[i];
        }
    }
    return out;
}

int intField(const std::string& json, const std::string& key) {
    std::smatch m;
    std::regex re("\"" + key + "\": ([0-9]+)");
    return std::regex_search(json, m, re) ? std::stoi(m[1].str()) : 0;
}

// The shared include a GLSL exercise stands in for (the course table's shader lines).
const math::CourseShader* shaderOf(const Exercise& ex) { return math::findCourseShader(ex.symbol); }

// --exercise-impl: "reference" or "mistake:ID", one of the exercise's own (never student code).
const Impl* fixedImpl(const Exercise& ex, const std::string& impl) {
    if (impl.empty()) return nullptr;
    if (impl == "reference") return &ex.reference;
    std::string allowed = "reference";
    for (const Mistake& m : ex.mistakes) {
        if (impl == std::string("mistake:") + m.id) return &m.impl;
        allowed += std::string(", mistake:") + m.id;
    }
    throw UsageError(
        i18n::format(_("--exercise-impl: {1} has no implementation \"{2}\" (allowed: {3})"), {ex.id, impl, allowed}));
}

}  // namespace

Session::Session(const std::string& name, const std::string& impl, const std::string& demoId,
                 gl::ShaderLibrary& shaders)
    : ex_(lookUp(name, demoId)), shaders_(shaders), fixed_(fixedImpl(ex_, impl)), fixedName_(impl) {
    live_ = ex_.kind == Kind::Glsl ? shaderOf(ex_) != nullptr : math::hasCourseEntry(ex_.symbol);
    // The first view (the panel's switch changes it): MATHSYNTH_EXERCISE_VIEW=reference|mine|difference,
    // for an offscreen picture of one of them.
    if (const char* v = std::getenv("MATHSYNTH_EXERCISE_VIEW"); v && *v) {
        const std::string view = v;
        if (view == "reference") view_ = View::Reference;
        else if (view == "difference") view_ = View::Difference;
        else if (view != "mine")
            throw UsageError(i18n::format(
                _("MATHSYNTH_EXERCISE_VIEW: bad value \"{1}\" (allowed: reference, mine, difference)"), {view}));
    }
    if (fixed_) {
        // A teacher's or a test's look at a known implementation: no student file, no check.
        haveResult_ = true;
        status_ = "fixed";
        if (ex_.kind == Kind::Glsl) {
            // A new file of its own (O_EXCL: never one that was there, nor a link someone placed).
            const fs::path file =
                fs::temp_directory_path() / ("mathsynth-" + std::to_string(::getpid()) + "-" + ex_.id + ".glsl");
            const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
            if (fd < 0) throw RuntimeError(i18n::format(_("cannot write {1}"), {file.string()}));
            fixedGlsl_ = file;
            const std::string& text = fixed_->glsl;
            const bool written = ::write(fd, text.data(), text.size()) == ssize_t(text.size());
            if (::close(fd) != 0 || !written) throw RuntimeError(i18n::format(_("cannot write {1}"), {file.string()}));
        } else {
            studentFn_ = fixed_->fn;
        }
        apply();
        return;
    }
    source_ = workFolder() / ex_.file();
    // The same cache as `./run check` for this folder; the shared object the check built (and
    // judged) is named in its --json, and that is the one loaded.
    const fs::path cache = defaultCacheDir(workFolder().string());
    std::error_code ec;
    fs::create_directories(cache, ec);
    json_ = cache / ("demo-" + std::string(ex_.id) + "-" + std::to_string(::getpid()) + ".json");
    if (!fs::exists(source_))
        throw UsageError(i18n::format(
            _("--exercise: {1} does not exist yet: run ./run check once (it copies the stubs)"), {source_.string()}));
    // The first check runs to its end: the first frame (and an offscreen run) shows the student's code.
    sourceStamp_ = stampOf(source_);
    startCheck();
    worker_.join();
    poll();
}

Session::~Session() {
    if (worker_.joinable()) worker_.join();
    std::error_code ec;
    if (!json_.empty()) fs::remove(json_, ec);
    if (!fixedGlsl_.empty()) fs::remove(fixedGlsl_, ec);
    math::unplugCourse();
    if (const math::CourseShader* sh = ex_.kind == Kind::Glsl ? shaderOf(ex_) : nullptr)
        shaders_.setIncludeOverride(sh->include, fs::path(), "");
}

std::string Session::preset() const { return math::coursePreset(ex_.symbol); }

std::unique_ptr<ExerciseHook> openSession(const ExerciseRequest& r) {
    return std::make_unique<Session>(r.name, r.impl, r.demoId, *r.shaders);
}

void Session::startCheck() {
    if (worker_.joinable()) worker_.join();
    running_ = true;
    finished_ = false;
    // An argument vector, never a shell: the folder's name is the student's (a ' in it is fine).
    std::vector<std::string> argv = {MATHSYNTH_EXERCISE_CHECK_BIN, ex_.id, "--lang", i18n::code(i18n::current()),
                                     "--work", workFolder().string(), "--json", json_.string()};
    worker_ = std::thread([this, argv] {
        (void)runProgram(argv, "", 0);
        finished_ = true;
    });
}

void Session::readResult() {
    std::ifstream in(json_);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string json = ss.str();
    if (json.empty()) return;
    haveResult_ = true;
    status_ = field(json, "status");
    caseLabel_ = field(json, "case");
    input_ = field(json, "input");
    expected_ = field(json, "expected");
    got_ = field(json, "got");
    mistake_ = field(json, "mistake");
    message_ = field(json, "message");
    where_ = field(json, "where");
    if (const std::string lib = field(json, "lib"); !lib.empty() && fs::path(lib) != lib_) {
        lib_ = lib;
        libStamp_ = {};  // a new build: load it
    }
    passed_ = intField(json, "passed");
    total_ = intField(json, "total");
}

void Session::loadLibrary() {
    // dlopen caches by path: a fresh name for each build loads the new code.
    fs::path copy =
        lib_.parent_path() / ("demo-" + std::to_string(::getpid()) + "-" + std::to_string(++loads_) + ".so");
    std::error_code ec;
    fs::copy_file(lib_, copy, fs::copy_options::overwrite_existing, ec);
    if (ec) return;
    try {
        Impl impl = loadStudent(ex_, copy.string(), source_.string());
        studentFn_ = impl.fn;  // the old library stays loaded: a frame may still be using it
    } catch (const std::exception& e) {
        message_ = e.what();
    }
    fs::remove(copy, ec);  // the mapping stays valid
}

void Session::apply() { applyView(view_ == View::Difference ? View::Mine : view_); }

void Session::usePass(View pass) { applyView(pass); }

void Session::applyView(View view) {
    const bool mine = view == View::Mine && status_ != "todo" && status_ != "crashed" && status_ != "timeout" &&
                      status_ != "compile-error" && status_ != "missing";
    if (ex_.kind == Kind::Cpp) {
        math::unplugCourse();
        if (mine && studentFn_) math::plugCourse(ex_.symbol, studentFn_);
    } else if (const math::CourseShader* sh = shaderOf(ex_)) {
        const fs::path file = fixed_ ? fixedGlsl_ : source_;
        shaders_.setIncludeOverride(sh->include, mine ? file : fs::path(), sh->define);
    }
}

bool Session::poll() {
    if (fixed_) return false;
    bool changed = false;
    if (finished_) {
        finished_ = false;
        running_ = false;
        readResult();
        changed = true;
    }
    const auto sourceStamp = stampOf(source_);
    if (!running_ && sourceStamp != sourceStamp_) {
        sourceStamp_ = sourceStamp;
        startCheck();
    }
    if (ex_.kind == Kind::Cpp && !lib_.empty()) {
        const auto libStamp = stampOf(lib_);
        if (libStamp != libStamp_ && fs::exists(lib_)) {
            libStamp_ = libStamp;
            loadLibrary();
            changed = true;
        }
    }
    if (changed) apply();
    return changed;
}

namespace {
// The checker's status id ("failing", "compile-error", ...) in the reader's language.
std::string statusWord(const std::string& id) {
    if (id == "failing") return _("failing");
    if (id == "compile-error") return _("does not compile");
    if (id == "crashed") return _("crashed");
    if (id == "timeout") return _("too long");
    if (id == "missing") return _("not found");
    return id;
}
}  // namespace

std::string Session::statusLine() const {
    if (fixed_)
        return i18n::format(_("exercise {1}: drawn with {2} (--exercise-impl), not checked"), {ex_.id, fixedName_});
    if (!haveResult_) return i18n::format(_("exercise {1}: checking..."), {ex_.id});
    if (status_ == "done")
        return i18n::format(_("exercise {1}: done ({2}/{3})"),
                            {ex_.id, std::to_string(passed_), std::to_string(total_)});
    if (status_ == "todo") return i18n::format(_("exercise {1}: to do"), {ex_.id});
    // The message too when there is a case (e.g. "your function returned NaN for …"): a terminal shows it, not only the
    // panel.
    if (!caseLabel_.empty() && !message_.empty())
        return i18n::format(_("exercise {1}: {2} at {3}: {4}"), {ex_.id, statusWord(status_), caseLabel_, message_});
    return i18n::format(_("exercise {1}: {2} at {3}"),
                        {ex_.id, statusWord(status_), caseLabel_.empty() ? message_ : caseLabel_});
}

void Session::drawPanel() {
    if (!ImGui::CollapsingHeader((std::string(_("Exercise")) + "##exercise").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        return;
    ImGui::TextWrapped("%s", i18n::format(_("{1}: {2}"), {ex_.id, _(ex_.title)}).c_str());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", source_.string().c_str());
    ImGui::PopStyleColor();

    // Reference | Mine
    int v = static_cast<int>(view_);
    bool switched = ImGui::RadioButton((std::string(_("Reference")) + "##exref").c_str(), &v, 0);
    ImGui::SameLine();
    switched = ImGui::RadioButton((std::string(_("Mine")) + "##exmine").c_str(), &v, 1) || switched;
    ImGui::SameLine();
    switched = ImGui::RadioButton((std::string(_("Difference")) + "##exdiff").c_str(), &v, 2) || switched;
    if (switched) {
        view_ = static_cast<View>(v);
        apply();
    }
    if (view_ == View::Difference) ui::note(_("The scene shows |mine − reference| × 4: black where they agree."));
    if (!live_)
        ui::note(
            _("This demo's picture does not use this function: the switch changes nothing here; the status below is "
              "live."));

    // The status, live.
    const ImVec4 green(0.45f, 0.9f, 0.45f, 1.0f), red(1.0f, 0.45f, 0.4f, 1.0f), grey(0.7f, 0.7f, 0.7f, 1.0f);
    if (!haveResult_ || running_) wrapped(grey, _("checking..."));
    if (haveResult_) {
        if (status_ == "done")
            wrapped(green,
                    i18n::format(_("✓ done: {1}/{2} cases pass"), {std::to_string(passed_), std::to_string(total_)}));
        else if (status_ == "todo")
            wrapped(grey, _("à faire / to do: remove the TODO() line and write the function"));
        else if (fixed_)
            wrapped(grey, statusLine());
        else {
            wrapped(red, i18n::format(_("✗ {1}"), {statusWord(status_)}));
            if (!caseLabel_.empty()) ImGui::TextWrapped("%s", i18n::format(_("case: {1}"), {caseLabel_}).c_str());
            if (!input_.empty()) ImGui::TextWrapped("%s", i18n::format(_("input: {1}"), {input_}).c_str());
            if (!expected_.empty()) ImGui::TextWrapped("%s", i18n::format(_("expected: {1}"), {expected_}).c_str());
            if (!got_.empty()) ImGui::TextWrapped("%s", i18n::format(_("yours: {1}"), {got_}).c_str());
            if (!where_.empty()) ImGui::TextWrapped("%s", where_.c_str());
            if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
            for (const Mistake& m : ex_.mistakes)
                if (mistake_ == m.id) {
                    wrapped(red, i18n::format(_("Known mistake: {1}."), {_(m.name)}));
                    ImGui::TextWrapped("%s", i18n::format(_("Hint: {1}"), {_(m.hint)}).c_str());
                }
        }
    }
    // Hints, one level at a time.
    for (int i = 0; i < hintsShown_; ++i)
        ImGui::TextWrapped("%s", i18n::format(_("Hint {1}/3: {2}"), {std::to_string(i + 1), _(ex_.hints[i])}).c_str());
    if (hintsShown_ < 3 &&
        ImGui::Button((std::string(hintsShown_ == 0 ? _("Show a hint") : _("Another hint")) + "##exhint").c_str()))
        ++hintsShown_;
}

}  // namespace ms::exercise
