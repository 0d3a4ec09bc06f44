// The teacher's presets file (app/preset_file): save → load gives the same values, and
// every mistake in the file is one line naming FILE:LINE.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "app/params.hpp"
#include "app/preset_file.hpp"
#include "core/language.hpp"
#include "process.hpp"
#include "test_config.hpp"

namespace {

struct Rig {
    float a = 0.0f, angle = 0.0f;
    glm::vec3 v{0.0f};
    glm::vec4 q{1.0f, 0.0f, 0.0f, 0.0f};
    bool b = false;
    int e = 0, n = 2;
    ms::Params p;
    Rig() {
        p.addFloat("a", &a, 0.0f, -10.0f, 10.0f);
        p.addFloat("angle_deg", &angle, 0.0f, -360.0f, 360.0f).unit("°");
        p.addVec3("v", &v, glm::vec3(0.0f), -5.0f, 5.0f);
        p.addVec4("q", &q, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f), -1.0f, 1.0f);
        p.addBool("b", &b, false);
        p.addEnum("e", &e, {"one", "two", "three"}, 0);
        p.addInt("n", &n, 2, 1, 9);
        p.addPreset("builtin", "Built in", {{"a", "1"}});
    }
};

std::string write(const std::string& name, const std::string& text) {
    const std::string path = ms::test::outputDir("preset-file") + "/" + name;
    std::ofstream(path) << text;
    return path;
}

// The message of the UsageError `f` throws, "" when it throws none.
template <class F>
std::string error(F f) {
    try {
        f();
    } catch (const ms::UsageError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(PresetFile, SavedStateRoundTrips) {
    Rig r;
    // Values a slider or a drag gives: not short decimals.
    r.a = std::nextafter(0.1234567f, 1.0f);
    r.angle = -123.456789f;
    r.v = {1.0f / 3.0f, -2.0f / 7.0f, 4.9999995f};
    r.q = {0.70710677f, 0.0f, 0.70710677f, 0.0f};
    r.b = true;
    r.e = 2;
    r.n = 7;
    const ms::Preset saved{"mine 1", "mine 1", ms::currentValues(r.p)};
    const float a = r.a, angle = r.angle;
    const glm::vec3 v = r.v;
    const glm::vec4 q = r.q;
    const std::string path = ms::test::outputDir("preset-file") + "/roundtrip.presets";
    std::filesystem::remove(path);
    ms::appendPreset(path, "rig", saved);
    ms::appendPreset(path, "rig", {"mine 2", "mine 2", {{"n", "3"}}});

    r.p.resetAll();
    const auto loaded = ms::readPresetsFile(path, r.p);
    ASSERT_EQ(loaded.size(), 2u);
    EXPECT_EQ(loaded[0].name, "mine 1");
    EXPECT_EQ(r.a, 0.0f) << "reading a file leaves the parameters at their defaults";
    for (const auto& p : loaded) r.p.addPreset(p.name, p.title, p.values);
    r.p.applyPreset("mine 1");
    EXPECT_EQ(r.a, a);  // bit for bit: the file holds the shortest decimal that reads back the same
    EXPECT_EQ(r.angle, angle);
    EXPECT_EQ(r.v, v);
    EXPECT_EQ(r.q, q);
    EXPECT_TRUE(r.b);
    EXPECT_EQ(r.e, 2);
    EXPECT_EQ(r.n, 7);
    r.p.applyPreset("mine 2");
    EXPECT_EQ(r.n, 3);
    EXPECT_EQ(r.a, 0.0f);  // over the defaults, not over the previous preset
}

TEST(PresetFile, OnlyWhatDiffersFromTheDefaultsIsSaved) {
    Rig r;
    r.a = 2.0f;
    const auto values = ms::currentValues(r.p);
    ASSERT_EQ(values.size(), 1u);
    EXPECT_EQ(values[0], (std::pair<std::string, std::string>("a", "2")));
}

TEST(PresetFile, CommentsAndBlankLinesAreIgnored) {
    Rig r;
    const std::string path =
        write("comments.presets", "# my lecture\n\n[step one]\n  # the point\na = 2.5\n\nv=1,2,3\n[step two]\ne=two\n");
    const auto loaded = ms::readPresetsFile(path, r.p);
    ASSERT_EQ(loaded.size(), 2u);
    EXPECT_EQ(loaded[0].name, "step one");
    EXPECT_EQ(loaded[0].values.size(), 2u);
    EXPECT_EQ(loaded[1].values[0], (std::pair<std::string, std::string>("e", "two")));
}

// The demos' own presets are this format too: `title` and `caption` are a preset's words, not
// parameters, and the name stays its title when it has none (a teacher's file).
TEST(PresetFile, TitleAndCaptionAreWordsNotValues) {
    Rig r;
    const std::string path =
        write("words.presets", "[one]\ntitle = One: a = 2\ncaption = What to see; a = 2.\na = 2\n[two]\nn=3\n");
    const auto loaded = ms::readPresetsFile(path, r.p);
    ASSERT_EQ(loaded.size(), 2u);
    EXPECT_EQ(loaded[0].title, "One: a = 2");
    EXPECT_EQ(loaded[0].caption, "What to see; a = 2.");
    ASSERT_EQ(loaded[0].values.size(), 1u);
    EXPECT_EQ(loaded[0].values[0], (std::pair<std::string, std::string>("a", "2")));
    EXPECT_EQ(loaded[1].title, "two");
    EXPECT_EQ(loaded[1].caption, "");
    EXPECT_EQ(error([&] { ms::readPresetsFile(write("empty-title.presets", "[one]\ntitle =\n"), r.p); }),
              path.substr(0, path.rfind('/')) +
                  "/empty-title.presets:2: 'title' is empty in preset 'one': allowed a line of text");
    EXPECT_NE(error([&] {
                  ms::readPresetsFile(write("twice.presets", "[one]\ncaption = a\ncaption = b\n"), r.p);
              }).find(":3: parameter 'caption' given twice"),
              std::string::npos);
}

// A demo's own file missing or broken is the program's error (RuntimeError), naming the file.
TEST(PresetFile, ADemosOwnFileMissingOrBrokenIsARuntimeError) {
    Rig r;
    try {
        ms::readDemoPresets("/nonexistent/01_x/presets.ini", r.p);
        ADD_FAILURE() << "no error";
    } catch (const ms::UsageError&) {
        ADD_FAILURE() << "a usage error: the command line did not name this file";
    } catch (const ms::RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/01_x/presets.ini"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ms::readDemoPresets(write("broken-demo.ini", "[x]\na = 99\n"), r.p), ms::RuntimeError);
}

TEST(PresetFile, MistakesNameFileLineAndWhatIsAllowed) {
    struct Case {
        const char* text;
        int line;
        const char* says;
    };
    const Case cases[] = {
        {"[x]\na=2\nnope=1\n", 3, "unknown parameter 'nope'"},
        {"[x]\na=11\n", 2, "[-10, 10]"},
        {"[x]\na=1.5.2\n", 2, "not a number"},
        {"[x]\nv=1,2\n", 2, "expected 3 comma-separated numbers"},
        {"[x]\ne=four\n", 2, "one of one|two|three"},
        {"a=2\n", 1, "before any [NAME] header"},
        {"[x]\njust words\n", 2, "NAME=VALUE"},
        {"[x\n", 1, "[NAME]"},
        {"[builtin]\n", 1, "already exists"},
        {"[x]\n[x]\n", 2, "already exists"},
        {"[]\n", 1, "needs a name"},
        {"[x]\na=1\na=2\n", 3, "given twice"},
    };
    int i = 0;
    for (const Case& c : cases) {
        Rig r;
        const std::string path = write("bad" + std::to_string(i++) + ".presets", c.text);
        const std::string msg = error([&] { ms::readPresetsFile(path, r.p); });
        EXPECT_EQ(msg.rfind(path + ":" + std::to_string(c.line) + ": ", 0), 0u) << c.text << " → " << msg;
        EXPECT_NE(msg.find(c.says), std::string::npos) << c.text << " → " << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        EXPECT_EQ(r.a, 0.0f);
    }
    Rig r;
    EXPECT_NE(error([&] { ms::readPresetsFile("/nonexistent/x.presets", r.p); }).find("/nonexistent/x.presets"),
              std::string::npos);
}

// The name Ctrl+S suggests is in the user's language, and what is stored is what was shown
// ("mine 1" in the French window).
TEST(PresetFile, TheSuggestedNameSpeaksFrench) {
    Rig r;
    ms::i18n::init(ms::i18n::Language::French, MATHSYNTH_LOCALE_DIR);
    const std::string first = ms::nextPresetName(r.p.presets());
    r.p.addPreset(first, first, {});
    const std::string second = ms::nextPresetName(r.p.presets());
    ms::i18n::select(ms::i18n::Language::English);
    EXPECT_EQ(first, "perso 1");
    EXPECT_EQ(second, "perso 2");
    EXPECT_EQ(ms::presetNameProblem(first, {}), "") << "the suggestion must be a valid name";
    EXPECT_EQ(ms::nextPresetName(r.p.presets()), "mine 1");  // English has its own numbering
}

TEST(PresetFile, NamesAndDefaultPath) {
    Rig r;
    EXPECT_EQ(ms::nextPresetName(r.p.presets()), "mine 1");
    r.p.addPreset("mine 1", "mine 1", {});
    EXPECT_EQ(ms::nextPresetName(r.p.presets()), "mine 2");
    EXPECT_NE(ms::presetNameProblem("mine 1", r.p.presets()), "");
    EXPECT_NE(ms::presetNameProblem("a]b", r.p.presets()), "");
    EXPECT_EQ(ms::presetNameProblem("w to 0", r.p.presets()), "");
    setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(ms::defaultPresetsPath("rotations"), "/tmp/xdg-test/mathsynth/rotations.presets");
    unsetenv("XDG_CONFIG_HOME");
    setenv("HOME", "/home/teacher", 1);
    EXPECT_EQ(ms::defaultPresetsPath("rotations"), "/home/teacher/.config/mathsynth/rotations.presets");
}

// Only a regular file is read, and no file can make the demo hang, swallow memory
// or print pages of error.
TEST(PresetFile, AFolderOrADeviceIsRefused) {
    Rig r;
    const std::string dir = ms::test::outputDir("preset-file");
    EXPECT_EQ(error([&] { ms::readPresetsFile(dir, r.p); }),
              "presets file " + dir + " is a folder: allowed a regular file");
    EXPECT_EQ(error([&] { ms::readPresetsFile("/dev/zero", r.p); }),
              "presets file /dev/zero is a device: allowed a regular file");
}

TEST(PresetFile, AByteOrderMarkIsAccepted) {
    Rig r;
    const auto loaded = ms::readPresetsFile(write("bom.presets", "\xEF\xBB\xBF[with bom]\na=2\n"), r.p);
    ASSERT_EQ(loaded.size(), 1u);
    EXPECT_EQ(loaded[0].name, "with bom");
    // Elsewhere it is no name's part, and the message shows it instead of printing it raw.
    const std::string msg = error([&] {
        ms::readPresetsFile(write("bom2.presets",
                                  "[x]\n\xEF\xBB\xBF"
                                  "a=2\n"),
                            r.p);
    });
    EXPECT_NE(msg.find("\\uFEFF"), std::string::npos) << msg;
}

TEST(PresetFile, AHugeValueGivesAShortOneLineError) {
    Rig r;
    const std::string path = write("huge-value.presets", "[x]\na=" + std::string(10'000'000, '9') + "\n");
    const std::string msg = error([&] { ms::readPresetsFile(path, r.p); });
    EXPECT_LT(msg.size(), 400u) << msg.substr(0, 400);
    EXPECT_NE(msg.find(std::string(60, '9') + "…"), std::string::npos) << msg.substr(0, 400);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    // Past the cap the file is not even read.
    const std::string bigger = write("too-big.presets", "[x]\na=" + std::string(50'000'000, '9') + "\n");
    EXPECT_EQ(error([&] { ms::readPresetsFile(bigger, r.p); }),
              "presets file " + bigger + " is 50 MB: allowed at most 16 MB");
    std::filesystem::remove(bigger);
}

TEST(PresetFile, ANulOrAControlCharacterIsEscaped) {
    Rig r;
    const std::string msg = error([&] {
        ms::readPresetsFile(write("nul.presets", std::string("[x]\na=1\0"
                                                             "2\x1b[2J\n",
                                                             14)),
                            r.p);
    });
    EXPECT_EQ(msg.find('\0'), std::string::npos);
    EXPECT_EQ(msg.find('\x1b'), std::string::npos);
    EXPECT_NE(msg.find("'1\\x002\\x1B[2J'"), std::string::npos) << msg;
}

// 20k presets took 1.1 s and 100k took 56 s (a scan of every earlier name per preset). Now
// one lookup each; a file holds at most 10000 (the time is printed, not asserted).
TEST(PresetFile, ManyPresetsLoadInLinearTimeUpToTheCap) {
    auto file = [](int n) {
        std::ostringstream text;
        for (int i = 0; i < n; ++i) text << "[p" << i << "]\na=" << (i % 10) << "\nn=" << (1 + i % 9) << "\n";
        return write("many-" + std::to_string(n) + ".presets", text.str());
    };
    for (const int n : {2500, 5000, 10000}) {
        Rig r;
        const std::string path = file(n);
        const auto t0 = std::chrono::steady_clock::now();
        const auto loaded = ms::readPresetsFile(path, r.p);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%d presets loaded in %.3f s\n", n, s);
        EXPECT_EQ(loaded.size(), size_t(n));
    }
    Rig r;
    const std::string path = file(100000);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string msg = error([&] { ms::readPresetsFile(path, r.p); });
    std::printf("100000 presets refused in %.3f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    EXPECT_EQ(msg, path + ":30001: more than 10000 presets: allowed at most 10000 in one file");
}
