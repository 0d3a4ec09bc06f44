// --gl-debug on each backend: a GL error made on purpose is caught by the
// KHR_debug callback the framework installs, and reported as one error naming
// where it happened and the driver's message; glGetError codes print in hex.
//   gl_debug_test --backend egl|osmesa|window   (window: under xvfb-run)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "gl/debug_output.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"
#include "platform/context.hpp"
#include "core/config.hpp"

namespace {

std::string gBackend = "egl";

std::unique_ptr<ms::GlContext> makeContext() {
    if (gBackend == "window") return ms::createWindowContext("gl_debug_test", {64, 64}, false, true);
    if (gBackend == "osmesa") return ms::createOsMesaContext({64, 64});
    return ms::createEglContext({64, 64}, true);
}

std::string messageOf(ms::gl::DebugOutput& debug, const std::string& where) {
    try {
        debug.check(where);
    } catch (const ms::RuntimeError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(GlErrorText, IsRealHexWithTheName) {
    EXPECT_EQ(ms::gl::errorText(GL_INVALID_OPERATION), "0x0502 GL_INVALID_OPERATION");  // 1282 in decimal
    EXPECT_EQ(ms::gl::errorText(GL_INVALID_FRAMEBUFFER_OPERATION), "0x0506 GL_INVALID_FRAMEBUFFER_OPERATION");
    EXPECT_EQ(ms::gl::hexCode(0xBEEF), "0xBEEF");
}

TEST(GlDebug, CatchesAnErrorTheMomentItHappens) {
    if (gBackend == "osmesa" && !ms::osmesaBuilt()) GTEST_SKIP() << "osmesa is not built here";
    auto context = makeContext();
    ms::gl::loadFunctions(context->procAddress());
    ms::gl::DebugOutput debug(false);
    EXPECT_EQ(messageOf(debug, "a clean frame"), "");
    glEnable(0xFFFF);  // not a capability: GL_INVALID_ENUM
    EXPECT_EQ(debug.errorCount(), 1) << "the callback was not called inside the faulty call";
    const std::string m = messageOf(debug, "frame 3");
    EXPECT_NE(m.find("OpenGL debug output reported an error"), std::string::npos) << m;
    EXPECT_NE(m.find("GL_INVALID_ENUM"), std::string::npos) << m;
    EXPECT_NE(m.find("during frame 3"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    EXPECT_EQ(messageOf(debug, "the next frame"), "") << "an error is reported once";
}

TEST(GlDebug, WithoutTheCallbackGlGetErrorStillNamesTheCodeInHex) {
    if (gBackend == "osmesa" && !ms::osmesaBuilt()) GTEST_SKIP() << "osmesa is not built here";
    auto context = makeContext();
    ms::gl::loadFunctions(context->procAddress());
    glEnable(0xFFFF);
    try {
        ms::gl::checkError("a test");
        FAIL() << "no error reported";
    } catch (const ms::RuntimeError& e) {
        EXPECT_STREQ(e.what(), "OpenGL error 0x0500 GL_INVALID_ENUM in a test");
    }
}

TEST(GlDebug, StrictProgramsRefuseANanUniform) {
    if (gBackend == "osmesa" && !ms::osmesaBuilt()) GTEST_SKIP() << "osmesa is not built here";
    auto context = makeContext();
    ms::gl::loadFunctions(context->procAddress());
    ms::gl::ShaderLibrary shaders(MATHSYNTH_SHADER_DIR);
    shaders.setStrict(true);
    ms::gl::Program& p = shaders.load("common/line.vert", "common/line.frag");
    p.use();
    glm::mat4 m(1.0f);
    p.set("viewProj", m);  // finite: fine
    m[2][1] = std::nanf("");
    try {
        p.set("viewProj", m);
        FAIL() << "a NaN uniform was accepted";
    } catch (const ms::RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("non-finite value (nan) sent to uniform 'viewProj'"), std::string::npos)
            << e.what();
    }
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--backend" && i + 1 < argc) gBackend = argv[++i];
    return RUN_ALL_TESTS();
}
