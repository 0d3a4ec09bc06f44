#include "web/shader_check.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"
#include "platform/context.hpp"

namespace fs = std::filesystem;

namespace ms::web {

json::Value checkAllShaders(const std::string& selector) {
    const auto context = createBrowserContext(selector);
    gl::loadFunctions(context->procAddress());
    const fs::path root = MATHSYNTH_SHADER_DIR;
    gl::ShaderLibrary shaders(root);
    shaders.setGlslEs(true);
    std::vector<std::string> files;  // relative to the root, sorted: a stable report
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file() && (e.path().extension() == ".vert" || e.path().extension() == ".frag"))
            files.push_back(fs::relative(e.path(), root).generic_string());
    std::sort(files.begin(), files.end());
    json::Value report = json::Value::object();
    report["renderer"] = gl::rendererString();
    int compiled = 0, linked = 0;
    json::Value failed = json::Value::array();
    auto fail = [&](const std::string& file, const std::string& error) {
        json::Value f = json::Value::object();
        f["file"] = file;
        f["error"] = error;
        failed.push(std::move(f));
    };
    for (const auto& file : files) {
        const GLenum type = fs::path(file).extension() == ".vert" ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER;
        try {
            glDeleteShader(shaders.compileStage(type, file));
            ++compiled;
        } catch (const RuntimeError& e) {
            fail(file, e.what());
        }
    }
    for (const auto& file : files) {
        if (fs::path(file).extension() != ".vert") continue;
        const std::string frag = fs::path(file).replace_extension(".frag").generic_string();
        if (std::find(files.begin(), files.end(), frag) == files.end()) continue;
        try {
            shaders.load(file, frag);
            ++linked;
        } catch (const RuntimeError& e) {
            fail(file + " + " + frag, e.what());
        }
    }
    report["files"] = int(files.size());
    report["compiled"] = compiled;
    report["linked"] = linked;
    report["failed"] = std::move(failed);
    return report;
}

}  // namespace ms::web
