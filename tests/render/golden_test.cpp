// Golden screenshots: every preset of a demo, rendered offscreen at 640x360,
// against tests/golden/<NN_topic>/<preset>.png — and the two headless backends
// against each other. One process per image, exactly as a user would run it.
//
//   golden_test --demo PATH --golden-dir DIR --backend egl|osmesa   compare with goldens
//   golden_test --demo PATH --golden-dir DIR --cross                egl against osmesa
//   golden_test --demo PATH --golden-dir DIR --backend egl --update regenerate the goldens
#include <gtest/gtest.h>

#include <algorithm>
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
    std::string demo, goldenDir, backend = "egl";
    bool cross = false, update = false;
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

class GoldenTest : public ::testing::Test {
public:
    GoldenTest(Config cfg, std::string preset) : cfg_(std::move(cfg)), preset_(std::move(preset)) {}

    void TestBody() override {
        const std::string out = test::outputDir("golden/" + demoName(cfg_.demo));
        if (cfg_.cross) return crossBackend(out);
        const std::string actualPath = out + "/" + preset_ + "." + cfg_.backend + ".png";
        const image::Image actual = test::renderDemo(cfg_.demo, cfg_.backend, {"--preset", preset_}, actualPath);
        ASSERT_GT(actual.width, 0);
        const std::string golden = cfg_.goldenDir + "/" + preset_ + ".png";
        if (cfg_.update) {
            fs::create_directories(cfg_.goldenDir);
            fs::copy_file(actualPath, golden, fs::copy_options::overwrite_existing);
            // The sidecar records what made the goldens (they are renderer-specific).
            std::ofstream side(cfg_.goldenDir + "/RENDERER.txt");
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
        // The scene always, the panel strictly where the ImGui version matches (golden_regions.hpp).
        std::map<std::string, std::string> meta;
        for (const auto& [k, v] : image::readPngText(actualPath)) meta[k] = v;
        const test::GoldenVerdict r = test::compareGolden(actual, expected, meta, test::readRendererFile(cfg_.goldenDir + "/RENDERER.txt"));
        std::printf("%s/%s on %s: %s\n", demoName(cfg_.demo).c_str(), preset_.c_str(), cfg_.backend.c_str(), r.report.c_str());
        if (!r.pass) {
            const std::string page = test::writeFailureReport(out, preset_ + "." + cfg_.backend, actual, expected, r.whole);
            FAIL() << preset_ << " differs from " << golden << ": " << r.failure << "see " << page;
        }
    }

private:
    void crossBackend(const std::string& out) {
        const image::Image egl = test::renderDemo(cfg_.demo, "egl", {"--preset", preset_}, out + "/" + preset_ + ".cross-egl.png");
        const image::Image osm = test::renderDemo(cfg_.demo, "osmesa", {"--preset", preset_}, out + "/" + preset_ + ".cross-osmesa.png");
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
        else {
            std::fprintf(stderr, "golden_test: unknown argument '%s'\n", a.c_str());
            return 2;
        }
    }
    if (cfg.demo.empty() || cfg.goldenDir.empty()) {
        std::fprintf(stderr, "golden_test: --demo PATH and --golden-dir DIR are required\n");
        return 2;
    }
    const std::vector<std::string> presets = listPresets(cfg.demo);
    const std::string suite = demoName(cfg.demo) + (cfg.cross ? ".cross" : "." + cfg.backend);
    for (const auto& p : presets)
        ::testing::RegisterTest(suite.c_str(), p.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                                [=]() -> ::testing::Test* { return new GoldenTest(cfg, p); });
    if (!cfg.cross && !cfg.update) {
        // Every preset has a golden, and every golden belongs to a preset.
        ::testing::RegisterTest(suite.c_str(), "GoldensMatchPresets", nullptr, nullptr, __FILE__, __LINE__,
                                [=]() -> ::testing::Test* {
                                    struct T : ::testing::Test {
                                        Config c;
                                        std::vector<std::string> presets;
                                        T(Config c_, std::vector<std::string> p) : c(std::move(c_)), presets(std::move(p)) {}
                                        void TestBody() override {
                                            EXPECT_FALSE(presets.empty()) << c.demo << " declares no preset";
                                            std::error_code ec;
                                            for (const auto& e : fs::directory_iterator(c.goldenDir, ec)) {
                                                if (e.path().extension() != ".png") continue;
                                                const std::string stem = e.path().stem().string();
                                                EXPECT_NE(std::find(presets.begin(), presets.end(), stem), presets.end())
                                                    << e.path() << " is not a preset of " << c.demo << " (stale golden?)";
                                            }
                                        }
                                    };
                                    return new T(cfg, presets);
                                });
    }
    return RUN_ALL_TESTS();
}
