// Fuzz tests that run a demo as a user would, with a fixed seed (the same runs every time).
//
//   fuzz_test --demo PATH --params
//     In range: every parameter at its minimum, then at its maximum (bools false/true,
//     enums first/last), every vector at zero length, every enum choice, and random
//     in-range configurations; each renders at a small size with the panel and exits 0
//     (with --gl-debug on: no GL error, no NaN or infinity sent to a uniform).
//     Malformed: NaN, inf, 1e400, 2^32+1, spaces, '+', hex, wrong arity, empty, unicode,
//     for a parameter of each type, NaN for every numeric parameter, and the numeric
//     flags; each exits 2 with one line quoting the value.
//   fuzz_test --demo PATH --flags
//     The same malformed values for the numeric flags (--size, --time, --frames, ...).
//   fuzz_test --demo PATH --font FONT.ttf
//     Truncated and bit-flipped copies of the real font as MATHSYNTH_FONT: each exits 0
//     or 1 (one line naming the file), none crashes.
//   fuzz_test --demo PATH --inputs
//     Files the user names: --presets given a FIFO, devices, a folder, a link to
//     /dev/zero, random bytes, bit-flipped and truncated copies of a good file, a BOM, NULs,
//     a huge line, too many presets; --from given bit-flipped and truncated copies of a real
//     screenshot and crafted ones. Each exits 0 or 2 within its limit, a refusal is one short
//     printable line, none crashes or hangs, and no input file is changed.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "font_mutants.hpp"
#include "image/image.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using ms::test::ProcessResult;

namespace {

std::string gDemo, gFont;
bool gFlags = false, gInputs = false;
constexpr std::uint32_t kSeed = 20261216u;

struct ParamInfo {
    std::string name, type;
    double lo = 0, hi = 1;
    std::vector<std::string> choices;
    int components() const { return type == "vec4" ? 4 : (type == "vec3" || type == "color") ? 3 : 1; }
    bool numeric() const { return type != "bool" && type != "enum"; }
};

std::string demoName() { return fs::path(gDemo).filename().string(); }

std::vector<ParamInfo> listParams() {
    const ProcessResult r = ms::test::runProcess({gDemo, "--list-params"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::vector<ParamInfo> out;
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);  // header
    const std::regex row(R"(^(\S+)\s+(float|int|bool|enum|color|vec3|vec4)\s+\S+\s+(.*)$)");
    const std::regex range(R"(\[([^,\]]+), ([^\]]+)\])");
    while (std::getline(in, line)) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        ParamInfo p{m[1], m[2]};
        const std::string allowed = m[3];
        std::smatch rm;
        if (p.type == "enum") {
            std::istringstream c(allowed.substr(7, allowed.find(' ', 7) - 7));  // "one of a|b|c"
            for (std::string s; std::getline(c, s, '|');) p.choices.push_back(s);
        } else if (std::regex_search(allowed, rm, range)) {
            p.lo = std::stod(rm[1]);
            p.hi = std::stod(rm[2]);
        }
        out.push_back(p);
    }
    EXPECT_FALSE(out.empty()) << "no parameter parsed from --list-params";
    return out;
}

std::string fmt(double v, const ParamInfo& p) {
    if (p.type == "int") return std::to_string(std::llround(v));
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string repeat(const std::string& s, int n) {
    std::string out = s;
    for (int i = 1; i < n; ++i) out += "," + s;
    return out;
}

using Config = std::vector<std::pair<std::string, std::string>>;

struct Counts {
    int runs = 0, ok = 0, refused = 0, runtimeErrors = 0, crashes = 0;
};

std::string describe(const Config& c) {
    std::string s;
    for (const auto& [k, v] : c) s += " --set " + k + "=" + v;
    return s;
}

ProcessResult render(const Config& c, const std::string& png) {
    std::vector<std::string> argv = {gDemo, "--backend", "egl", "--size", "160x90", "--time", "0.5", "--frames", "2",
                                     "--screenshot", png, "--gl-debug"};
    for (const auto& [k, v] : c) argv.insert(argv.end(), {"--set", k + "=" + v});
    return ms::test::runProcess(argv, {}, 120);
}

}  // namespace

TEST(ParamFuzz, InRangeValuesAndEveryExtremeRender) {
    if (gFont.size() || gFlags) GTEST_SKIP();
    const auto params = listParams();
    std::vector<std::pair<std::string, Config>> configs;
    Config lows, highs, zeros;
    size_t maxChoices = 0;
    for (const auto& p : params) {
        if (p.type == "bool") {
            lows.emplace_back(p.name, "false");
            highs.emplace_back(p.name, "true");
        } else if (p.type == "enum") {
            lows.emplace_back(p.name, p.choices.front());
            highs.emplace_back(p.name, p.choices.back());
            maxChoices = std::max(maxChoices, p.choices.size());
        } else {
            lows.emplace_back(p.name, repeat(fmt(p.lo, p), p.components()));
            highs.emplace_back(p.name, repeat(fmt(p.hi, p), p.components()));
            if (p.components() > 1 && p.lo <= 0 && p.hi >= 0) zeros.emplace_back(p.name, repeat("0", p.components()));
        }
    }
    configs.push_back({"every parameter at its minimum", lows});
    configs.push_back({"every parameter at its maximum", highs});
    if (!zeros.empty()) configs.push_back({"every vector at zero length", zeros});
    for (size_t k = 0; k < maxChoices; ++k) {
        Config c;
        for (const auto& p : params)
            if (p.type == "enum") c.emplace_back(p.name, p.choices[k % p.choices.size()]);
        configs.push_back({"enum choice " + std::to_string(k), c});
    }
    std::mt19937 rng(kSeed);
    for (int n = 0; n < 8; ++n) {
        Config c;
        for (const auto& p : params) {
            std::uniform_real_distribution<double> u(p.lo, p.hi);
            const int pick = std::uniform_int_distribution<int>(0, 3)(rng);  // 0: min, 1: max, else random
            if (p.type == "bool") c.emplace_back(p.name, pick % 2 ? "true" : "false");
            else if (p.type == "enum")
                c.emplace_back(p.name, p.choices[std::uniform_int_distribution<size_t>(0, p.choices.size() - 1)(rng)]);
            else {
                std::string v;
                for (int i = 0; i < p.components(); ++i)
                    v += (i ? "," : "") + fmt(pick == 0 ? p.lo : pick == 1 ? p.hi : u(rng), p);
                c.emplace_back(p.name, v);
            }
        }
        configs.push_back({"random configuration " + std::to_string(n), c});
    }
    const std::string out = ms::test::outputDir("fuzz/" + demoName());
    Counts counts;
    for (size_t i = 0; i < configs.size(); ++i) {
        const auto& [what, c] = configs[i];
        const ProcessResult r = render(c, out + "/in-range-" + std::to_string(i) + ".png");
        ++counts.runs;
        (r.exitCode == 0   ? counts.ok
         : r.exitCode == 2 ? counts.refused
         : r.exitCode == 1 ? counts.runtimeErrors
                           : counts.crashes)++;
        EXPECT_EQ(r.exitCode, 0) << what << " failed:" << describe(c) << "\n" << r.err;
    }
    std::printf("param fuzz %s, in range: %d runs, %d exit 0, %d refused, %d runtime errors, %d crashes\n",
                demoName().c_str(), counts.runs, counts.ok, counts.refused, counts.runtimeErrors, counts.crashes);
}

TEST(ParamFuzz, MalformedValuesAreRefusedWithOneLine) {
    if (gFont.size()) GTEST_SKIP();
    const auto params = listParams();
    const std::vector<std::string> numbers = {
        "nan", "NaN", "inf",       "-inf", "1e400", "-1e400", "4294967297", "-4294967297", "99999999999999999999",
        " 1",  "1 ",  "+1",        "0x10", "0x1p3", "",       "1_0",        "１",          "π",
        "1e",  ".5",  "1,2,3,4,5", "0,,0"};
    std::vector<std::pair<std::string, std::string>> cases;  // NAME, VALUE
    std::map<std::string, bool> typeDone;
    for (const auto& p : params) {
        if (p.numeric()) cases.emplace_back(p.name, repeat("nan", p.components()));  // every numeric parameter
        if (typeDone[p.type]) continue;
        typeDone[p.type] = true;
        if (p.type == "bool") {
            for (const char* v : {"", "2", "TRUE ", " true", "yes please", "１", "nan"}) cases.emplace_back(p.name, v);
        } else if (p.type == "enum") {
            for (const std::string& v : {std::string(""), p.choices[0] + " ", " " + p.choices[0], std::string("0"),
                                         std::string("nan"), std::string("é")})
                cases.emplace_back(p.name, v);
        } else if (p.components() == 1) {
            for (const auto& v : numbers) cases.emplace_back(p.name, v);
        } else {
            // The grammar is the scalar one, per component: a bad first component, then the arity.
            for (const char* v : {"nan", "inf", "1e400", " 0", "+0", "0x0", "", "１"})
                cases.emplace_back(p.name, v + std::string(",") + repeat("0", p.components() - 1));
            {
                cases.emplace_back(p.name, repeat("0", p.components() - 1));      // one short
                cases.emplace_back(p.name, repeat("0", p.components() + 1));      // one too many
                cases.emplace_back(p.name, repeat("0", p.components()) + ",");    // trailing comma
                cases.emplace_back(p.name, "0, " + repeat("0", p.components() - 1));  // a space inside
            }
        }
    }
    std::vector<std::vector<std::string>> runs;
    if (!gFlags)
        for (const auto& [name, value] : cases) runs.push_back({"--set", name + "=" + value});
    // The flags are the framework's, the same for every demo: checked once (fuzz.flags), not per demo.
    if (gFlags)
        for (const char* flag :
             {"--size", "--time", "--frames", "--ui-scale", "--probe", "--bench", "--monitor", "--window-pos"})
            for (const char* v :
                 {"nan", "inf", "1e400", "4294967297", " 16", "16 ", "+16", "0x10", "", "１６", "16x 16", "16,16,16"})
                runs.push_back({flag, v});
    Counts counts;
    for (const auto& args : runs) {
        std::vector<std::string> argv = {gDemo, "--backend", "egl", "--size", "160x90", "--screenshot",
                                         ms::test::outputDir("fuzz/" + demoName()) + "/refused.png"};
        if (args[0] == "--size") argv.erase(argv.begin() + 3, argv.begin() + 5);
        argv.insert(argv.end(), args.begin(), args.end());
        const ProcessResult r = ms::test::runProcess(argv, {}, 60);
        ++counts.runs;
        (r.exitCode == 0   ? counts.ok
         : r.exitCode == 2 ? counts.refused
         : r.exitCode == 1 ? counts.runtimeErrors
                           : counts.crashes)++;
        const std::string shown = args[0] + " '" + args[1] + "'";
        EXPECT_EQ(r.exitCode, 2) << shown << ": " << r.err;
        EXPECT_TRUE(!r.err.empty() && r.err.find('\n') == r.err.size() - 1) << shown << ": not one line:\n" << r.err;
        const std::string value = args[0] == "--set" ? args[1].substr(args[1].find('=') + 1) : args[1];
        EXPECT_NE(r.err.find("'" + value + "'"), std::string::npos)
            << shown << ": the message does not quote the value: " << r.err;
    }
    std::printf("%s fuzz %s, malformed: %d runs, %d refused (exit 2), %d exit 0, %d runtime errors, %d crashes\n",
                gFlags ? "flag" : "param", demoName().c_str(), counts.runs, counts.refused, counts.ok,
                counts.runtimeErrors, counts.crashes);
}

TEST(FontFuzz, CorruptedFontsExit0Or1AndNeverCrash) {
    if (gFont.empty()) GTEST_SKIP() << "run with --font FILE";
    const auto font = ms::test::readBytes(gFont);
    ASSERT_GT(font.size(), 1000u) << gFont;
    const auto mutants = ms::test::fontMutants(font, 16, 32, kSeed);
    const std::string dir = ms::test::outputDir("fuzz/font");
    Counts counts;
    for (const auto& m : mutants) {
        const std::string path = dir + "/" + m.name + ".ttf";
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(m.bytes.data()), std::streamsize(m.bytes.size()));
        const ProcessResult r = ms::test::runProcess(
            {gDemo, "--backend", "egl", "--size", "16x16", "--no-ui", "--screenshot", dir + "/out.png"},
            {"MATHSYNTH_FONT=" + path}, 60);
        ++counts.runs;
        (r.exitCode == 0   ? counts.ok
         : r.exitCode == 1 ? counts.runtimeErrors
         : r.exitCode == 2 ? counts.refused
                           : counts.crashes)++;
        EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 1)
            << m.name << ": exit " << r.exitCode << (r.timedOut ? " (timed out)" : "") << "\n"
            << r.err;
        if (r.exitCode == 1) {
            EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << m.name << ": not one line:\n" << r.err;
            EXPECT_NE(r.err.find(path), std::string::npos)
                << m.name << ": the message does not name the file: " << r.err;
        }
        if (r.exitCode == 0) fs::remove(path);  // keep only the refused ones, for a look
    }
    std::printf("font fuzz %s: %d runs, %d exit 0, %d refused (exit 1), %d other exits, %d crashes\n",
                demoName().c_str(), counts.runs, counts.ok, counts.runtimeErrors, counts.refused, counts.crashes);
}

namespace {
std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void writeBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }
std::string flipped(std::string b, std::mt19937& rng, size_t from) {
    const int flips = 1 + int(rng() % 4);
    for (int i = 0; i < flips && b.size() > from; ++i) b[from + rng() % (b.size() - from)] ^= char(1u << (rng() % 8));
    return b;
}
}  // namespace

TEST(InputFuzz, NamedFilesAreReadOrRefusedInOneLineNeverHang) {
    if (!gInputs) GTEST_SKIP() << "run with --inputs";
    const std::string dir = ms::test::outputDir("fuzz/inputs");
    std::mt19937 rng(kSeed);
    // What each case is given: the flag, the path; regular files are hashed before and after.
    std::vector<std::pair<std::string, std::string>> cases;
    auto file = [&](const std::string& flag, const std::string& name, const std::string& bytes) {
        writeBytes(dir + "/" + name, bytes);
        cases.emplace_back(flag, dir + "/" + name);
    };
    // --presets
    const std::string fifo = dir + "/fifo.presets";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::remove(dir + "/zero-link.presets");
    fs::create_symlink("/dev/zero", dir + "/zero-link.presets");
    fs::create_directories(dir + "/folder.presets");
    for (const std::string& p : {fifo, std::string("/dev/zero"), std::string("/dev/null"), std::string("/dev/urandom"),
                                 dir + "/zero-link.presets", dir + "/folder.presets"})
        cases.emplace_back("--presets", p);
    const std::string good =
        "# steps\n[one]\ncamera_yaw=10\ncamera_distance=4\n\n[two words]\ncamera_pitch=-20\ncamera_target=0,1,0\n";
    file("--presets", "good.presets", good);
    file("--presets", "bom.presets", "\xEF\xBB\xBF" + good);
    file("--presets", "crlf.presets", std::regex_replace(good, std::regex("\n"), "\r\n"));
    file("--presets", "nul.presets", std::string("[x]\ncamera_yaw=1\0" "2\n", 19));
    file("--presets", "escape.presets", "[x]\ncamera_yaw=\x1b[2J\x07\n");
    file("--presets", "long-line.presets", "[x]\ncamera_yaw=" + std::string(8'000'000, '7') + "\n");
    file("--presets", "long-name.presets", "[" + std::string(1'000'000, 'n') + "]\n");
    file("--presets", "too-big.presets", std::string(17'000'000, '#'));
    {
        std::string many;
        for (int i = 0; i < 10001; ++i) many += "[p" + std::to_string(i) + "]\n";
        file("--presets", "many.presets", many);
    }
    for (int i = 0; i < 12; ++i) {
        std::string bytes(size_t(1 + rng() % 4096), '\0');
        for (char& c : bytes) c = char(rng());
        file("--presets", "random-" + std::to_string(i) + ".presets", bytes);
    }
    for (int i = 0; i < 16; ++i) file("--presets", "flipped-" + std::to_string(i) + ".presets", flipped(good, rng, 0));
    for (int i = 0; i < 8; ++i)
        file("--presets", "cut-" + std::to_string(i) + ".presets", good.substr(0, rng() % good.size()));
    // --from
    const std::string shot = dir + "/shot.png";
    ASSERT_EQ(ms::test::runProcess({gDemo, "--offscreen", "--size", "32x32", "--no-ui", "--screenshot", shot}).exitCode,
              0);
    const std::string png = fileBytes(shot);
    const size_t idat = png.find("IDAT") - 4;  // the text chunks lie between IHDR and the pixels
    file("--from", "same.png", png);
    for (int i = 0; i < 12; ++i)
        file("--from", "flipped-" + std::to_string(i) + ".png",
             flipped(png.substr(0, idat), rng, 33) + png.substr(idat));
    for (int i = 0; i < 6; ++i) file("--from", "cut-" + std::to_string(i) + ".png", png.substr(0, rng() % png.size()));
    {
        std::string huge = png;  // IHDR's width and height: 16000x16000, CRC left wrong
        for (int at : {16, 20}) huge.replace(size_t(at), 4, std::string("\x00\x00\x3E\x80", 4));
        file("--from", "huge.png", huge);
    }
    cases.emplace_back("--from", dir + "/folder.presets");
    cases.emplace_back("--from", fifo);
    cases.emplace_back("--from", "/dev/zero");

    std::map<std::string, std::string> before;
    for (const auto& [flag, path] : cases)
        if (fs::is_regular_file(fs::symlink_status(path))) before[path] = fileBytes(path);
    int refused = 0, accepted = 0, crashes = 0, hangs = 0;
    for (const auto& [flag, path] : cases) {
        std::vector<std::string> argv = {gDemo, flag, path};
        if (flag == "--presets") argv.push_back("--list-presets");
        else argv.insert(argv.end(), {"--offscreen", "--no-ui", "--screenshot", dir + "/out.png"});
        const ProcessResult r = ms::test::runProcess(argv, {}, 20);
        (r.timedOut ? hangs : r.exitCode == 0 ? accepted : r.exitCode == 2 ? refused : crashes)++;
        EXPECT_TRUE(!r.timedOut && (r.exitCode == 0 || r.exitCode == 2))
            << flag << " " << path << ": exit " << r.exitCode << "\n"
            << r.err.substr(0, 500);
        if (r.exitCode == 2) {
            EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << path << ": not one line:\n" << r.err.substr(0, 500);
            EXPECT_LT(r.err.size(), 600u) << path << ": a long line:\n" << r.err.substr(0, 500);
            for (const unsigned char c : r.err)
                EXPECT_TRUE(c >= 0x20 || c == '\n') << path << ": a raw control byte " << int(c) << " in: " << r.err;
        }
    }
    int damaged = 0;
    for (const auto& [path, bytes] : before)
        if (fileBytes(path) != bytes) {
            ++damaged;
            ADD_FAILURE() << path << " was changed";
        }
    std::printf(
        "input fuzz %s: %zu cases, %d refused (exit 2), %d read (exit 0), %d crashes, %d hangs, %d files damaged\n",
        demoName().c_str(), cases.size(), refused, accepted, crashes, hangs, damaged);
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    bool params = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--demo" && i + 1 < argc) gDemo = argv[++i];
        else if (a == "--font" && i + 1 < argc) gFont = argv[++i];
        else if (a == "--params") params = true;
        else if (a == "--flags") params = gFlags = true;
        else if (a == "--inputs") gInputs = true;
    }
    if (gDemo.empty() || (gFont.empty() && !params && !gInputs)) {
        std::fprintf(stderr, "fuzz_test: --demo PATH and --params, --flags, --inputs or --font FILE are required\n");
        return 2;
    }
    if (gInputs) ::testing::GTEST_FLAG(filter) = "InputFuzz.*";
    else if (!params) ::testing::GTEST_FLAG(filter) = "FontFuzz.*";
    return RUN_ALL_TESTS();
}
