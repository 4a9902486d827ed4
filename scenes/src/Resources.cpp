#include <handson/scenes/Resources.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace handson {

std::string resourcesDir() {
    if (const char* env = std::getenv("HANDSON_RESOURCES")) return env;
    std::error_code ec;
#ifdef HANDSON_SOURCE_RESOURCES
    if (std::filesystem::is_directory(HANDSON_SOURCE_RESOURCES "/scenes", ec)) {
        return HANDSON_SOURCE_RESOURCES;
    }
#endif
    char exe[4096] = {};
    const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        const auto installed =
            std::filesystem::path(std::string(exe, static_cast<std::size_t>(n))).parent_path() /
            ".." / "share" / "handson";
        if (std::filesystem::is_directory(installed / "scenes", ec)) return installed.string();
    }
    return "resources";
}

std::vector<std::string> builtInScenes() {
    std::vector<std::string> names;
    std::error_code ec;
    const auto dir = std::filesystem::path(resourcesDir()) / "scenes";
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

SceneDescription findScene(const std::string& nameOrFile) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(nameOrFile, ec)) return loadScene(nameOrFile);
    const auto builtIn = std::filesystem::path(resourcesDir()) / "scenes" / (nameOrFile + ".json");
    if (std::filesystem::is_regular_file(builtIn, ec)) return loadScene(builtIn.string());
    std::string known;
    for (const auto& n : builtInScenes())
        known += (known.empty() ? "" : ", ") + n;
    throw SceneError(nameOrFile, 0, 0, "",
                     "no such scene file, and no built-in scene of that name (built in: " +
                         (known.empty() ? std::string("none found in ") + resourcesDir() : known) +
                         ")");
}

std::string referenceScript(const std::string& scene, const std::string& task) {
    const auto p =
        std::filesystem::path(resourcesDir()) / "scripts" / (scene + "-" + task + ".json");
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec) ? p.string() : std::string();
}

}  // namespace handson
