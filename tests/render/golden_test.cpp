// Golden screenshots: every preset of a demo, rendered offscreen at 640x360,
// against tests/golden/<NN_topic>/<preset>.png — and the two headless backends
// against each other. One process per image, exactly as a user would run it.
//
//   golden_test --demo PATH --golden-dir DIR --backend egl|osmesa   compare with goldens
//   golden_test --demo PATH --golden-dir DIR --cross                egl against osmesa
//   golden_test --demo PATH --golden-dir DIR --backend egl --update regenerate the goldens
//   golden_test ... --backend egl --update --variant --presets A,B
//                                              a golden for this renderer only (see rendererTag)
//   golden_test ... --lang fr [--presets A,B]  in French: DIR/fr/ holds a few presets (by default
//                                              the ones it has; --update on an empty folder takes the first)
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden_regions.hpp"
#include "process.hpp"
#include "render_check.hpp"

namespace fs = std::filesystem;
using namespace ms;

namespace {

struct Config {
    std::string demo, goldenDir, backend = "egl", lang;
    std::vector<std::string> presets;  // --presets, else every preset (a language: those with a golden)
    bool cross = false, update = false, variant = false;
};

std::vector<std::string> listPresets(const std::string& demo) {
    const auto r = test::runProcess({demo, "--list-presets"});
    if (r.exitCode != 0) throw std::runtime_error(demo + " --list-presets failed: " + r.err);
    std::vector<std::string> names;
    std::istringstream in(r.out);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) names.push_back(line.substr(0, line.find(' ')));
    return names;
}

std::string demoName(const std::string& demo) { return fs::path(demo).filename().string(); }

// Where another rasteriser really draws a preset differently (not a tolerance question: a pixel
// of an edge lands elsewhere), that preset has a golden of its own for that renderer, in
// DIR/variants/<tag>/PRESET.png with its RENDERER.txt; the test says when it uses one.
// The tag is the renderer's name and, for llvmpipe, its LLVM major version:
// "llvmpipe (LLVM 19.1.7, 256 bits)" -> "llvmpipe-llvm19".
std::string rendererTag(const std::string& glRenderer) {
    std::string tag = glRenderer.substr(0, glRenderer.find(' '));
    const auto llvm = glRenderer.find("LLVM ");
    if (llvm != std::string::npos) {
        tag += "-llvm";
        for (size_t i = llvm + 5; i < glRenderer.size() && std::isdigit(static_cast<unsigned char>(glRenderer[i])); ++i)
            tag += glRenderer[i];
    }
    for (char& c : tag)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
    return tag;
}

class GoldenTest : public ::testing::Test {
public:
    GoldenTest(Config cfg, std::string preset) : cfg_(std::move(cfg)), preset_(std::move(preset)) {}

    void TestBody() override {
        const std::string out = test::outputDir("golden/" + demoName(cfg_.demo));
        if (cfg_.cross) return crossBackend(out);
        const std::string actualPath =
            out + "/" + preset_ + (cfg_.lang.empty() ? "" : "." + cfg_.lang) + "." + cfg_.backend + ".png";
        std::vector<std::string> args = {"--preset", preset_};
        if (!cfg_.lang.empty()) args.insert(args.end(), {"--lang", cfg_.lang});
        const image::Image actual = test::renderDemo(cfg_.demo, cfg_.backend, args, actualPath);
        ASSERT_GT(actual.width, 0);
        std::map<std::string, std::string> meta;
        for (const auto& [k, v] : image::readPngText(actualPath)) meta[k] = v;
        const std::string variantDir = cfg_.goldenDir + "/variants/" + rendererTag(meta["gl_renderer"]);
        const bool useVariant = cfg_.variant || fs::exists(variantDir + "/" + preset_ + ".png");
        const std::string dir = useVariant ? variantDir : cfg_.goldenDir;
        const std::string golden = dir + "/" + preset_ + ".png";
        if (cfg_.update) {
            fs::create_directories(dir);
            fs::copy_file(actualPath, golden, fs::copy_options::overwrite_existing);
            // The sidecar records what made the goldens (they are renderer-specific).
            std::ofstream side(dir + "/RENDERER.txt");
            side << "# Goldens for " << demoName(cfg_.demo) << ", made with `./run goldens` on this renderer:\n";
            for (const auto& [k, v] : image::readPngText(actualPath))
                if (k == "backend" || k == "gl_renderer" || k == "gl_version" || k == "imgui" || k == "Software")
                    side << k << ": " << v << "\n";
            std::printf("updated %s\n", golden.c_str());
            return;
        }
        ASSERT_TRUE(fs::exists(golden)) << "no golden image " << golden
                                        << " — regenerate with: ./run goldens " << demoName(cfg_.demo);
        const image::Image expected = image::readPng(golden);
        if (useVariant)
            std::printf("%s/%s: this renderer (%s) has its own golden: %s\n", demoName(cfg_.demo).c_str(),
                        preset_.c_str(), meta["gl_renderer"].c_str(), golden.c_str());
        // The scene always, the panel strictly where the ImGui version matches (golden_regions.hpp).
        const test::GoldenVerdict r =
            test::compareGolden(actual, expected, meta, test::readRendererFile(dir + "/RENDERER.txt"));
        std::printf("%s/%s on %s: %s\n", demoName(cfg_.demo).c_str(), preset_.c_str(), cfg_.backend.c_str(),
                    r.report.c_str());
        if (!r.pass) {
            const std::string page =
                test::writeFailureReport(out, preset_ + "." + cfg_.backend, actual, expected, r.whole);
            FAIL() << preset_ << " differs from " << golden << ": " << r.failure << "see " << page;
        }
    }

private:
    void crossBackend(const std::string& out) {
        const image::Image egl =
            test::renderDemo(cfg_.demo, "egl", {"--preset", preset_}, out + "/" + preset_ + ".cross-egl.png");
        const image::Image osm =
            test::renderDemo(cfg_.demo, "osmesa", {"--preset", preset_}, out + "/" + preset_ + ".cross-osmesa.png");
        ASSERT_GT(egl.width, 0);
        ASSERT_GT(osm.width, 0);
        const image::CompareResult r = image::compare(egl, osm);
        std::printf("%s/%s egl vs osmesa: %s\n", demoName(cfg_.demo).c_str(), preset_.c_str(), r.summary().c_str());
        if (!r.pass) {
            const std::string page = test::writeFailureReport(out, preset_ + ".egl-vs-osmesa", egl, osm, r);
            FAIL() << "egl and osmesa differ for " << preset_ << ": " << r.summary() << "; see " << page;
        }
    }
    Config cfg_;
    std::string preset_;
};

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    Config cfg;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--demo" && i + 1 < argc) cfg.demo = argv[++i];
        else if (a == "--golden-dir" && i + 1 < argc) cfg.goldenDir = argv[++i];
        else if (a == "--backend" && i + 1 < argc) cfg.backend = argv[++i];
        else if (a == "--cross") cfg.cross = true;
        else if (a == "--update") cfg.update = true;
        else if (a == "--variant") cfg.variant = true;
        else if (a == "--lang" && i + 1 < argc) cfg.lang = argv[++i];
        else if (a == "--presets" && i + 1 < argc) {
            std::stringstream list(argv[++i]);
            for (std::string p; std::getline(list, p, ',');) cfg.presets.push_back(p);
        }
        else {
            std::fprintf(stderr, "golden_test: unknown argument '%s'\n", a.c_str());
            return 2;
        }
    }
    if (cfg.demo.empty() || cfg.goldenDir.empty()) {
        std::fprintf(stderr, "golden_test: --demo PATH and --golden-dir DIR are required\n");
        return 2;
    }
    const std::vector<std::string> all = listPresets(cfg.demo);
    std::vector<std::string> presets = cfg.presets.empty() ? all : cfg.presets;
    if (!cfg.lang.empty() && cfg.presets.empty()) {
        // A language's goldens are a few presets: the ones its folder holds.
        presets.clear();
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(cfg.goldenDir, ec))
            if (e.path().extension() == ".png") presets.push_back(e.path().stem().string());
        std::sort(presets.begin(), presets.end());
        if (presets.empty() && cfg.update && !all.empty()) presets.push_back(all.front());
    }
    for (const auto& p : presets)
        if (std::find(all.begin(), all.end(), p) == all.end()) {
            std::fprintf(stderr, "golden_test: '%s' is not a preset of %s\n", p.c_str(), cfg.demo.c_str());
            return 2;
        }
    const std::string suite =
        demoName(cfg.demo) + (cfg.lang.empty() ? "" : "." + cfg.lang) + (cfg.cross ? ".cross" : "." + cfg.backend);
    if (presets.empty()) {
        std::fprintf(
            stderr,
            "golden_test: no golden in %s — make one with: golden_test --demo %s --golden-dir %s --lang %s --update\n",
            cfg.goldenDir.c_str(), cfg.demo.c_str(), cfg.goldenDir.c_str(), cfg.lang.c_str());
        return 1;
    }
    for (const auto& p : presets)
        ::testing::RegisterTest(suite.c_str(), p.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                                [=]() -> ::testing::Test* { return new GoldenTest(cfg, p); });
    if (!cfg.cross && !cfg.update && cfg.lang.empty()) {
        // Every preset has a golden, and every golden belongs to a preset.
        ::testing::RegisterTest(suite.c_str(), "GoldensMatchPresets", nullptr, nullptr, __FILE__, __LINE__,
                                [=]() -> ::testing::Test* {
                                    struct T : ::testing::Test {
                                        Config c;
                                        std::vector<std::string> presets;
                                        T(Config c_, std::vector<std::string> p)
                                            : c(std::move(c_)), presets(std::move(p)) {}
                                        void TestBody() override {
                                            EXPECT_FALSE(presets.empty()) << c.demo << " declares no preset";
                                            std::error_code ec;
                                            for (const auto& e : fs::directory_iterator(c.goldenDir, ec)) {
                                                if (e.path().extension() != ".png") continue;
                                                const std::string stem = e.path().stem().string();
                                                EXPECT_NE(std::find(presets.begin(), presets.end(), stem),
                                                          presets.end())
                                                    << e.path() << " is not a preset of " << c.demo
                                                    << " (stale golden?)";
                                            }
                                        }
                                    };
                                    return new T(cfg, presets);
                                });
    }
    return RUN_ALL_TESTS();
}
