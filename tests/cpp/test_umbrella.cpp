// asmkin.hpp is the whole core: it includes every public header, and a translation unit that includes it
// alone reaches the newest headers' names.

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "asmkin/asmkin.hpp"
#include "test_support.hpp"

TEST_CASE("asmkin.hpp includes every public header", "[umbrella]") {
    const std::filesystem::path dir = std::filesystem::path(ASMKIN_SOURCE_DIR) / "cpp" / "include" / "asmkin";
    std::ifstream file(dir / "asmkin.hpp");
    REQUIRE(file);
    std::stringstream text;
    text << file.rdbuf();
    std::set<std::string> headers = {"version.hpp"};  // generated into the build tree from cpp/version.hpp.in
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".hpp" && entry.path().filename() != "asmkin.hpp")
            headers.insert(entry.path().filename().string());
    }
    CHECK(headers.size() >= 20);  // the listing found the headers
    for (const std::string& header : headers) {
        INFO(header << " is public in cpp/include/asmkin but asmkin.hpp does not include it");
        CHECK(asmkin_test::contains(text.str(), "#include \"asmkin/" + header + "\""));
    }
}

TEST_CASE("asmkin.hpp alone declares the workspace, the thread count and the vocabulary", "[umbrella]") {
    const asmkin::Mechanism m = asmkin::Mechanism::reference();
    asmkin::WorkspaceGrid grid;
    grid.n_steer = grid.n_rear = grid.n_front = grid.n_roll = 1;
    CHECK(asmkin::workspace_bounds(m, grid, 1).count == 1);
    CHECK(asmkin::num_threads() >= 1);
    CHECK(asmkin::joint_label(asmkin::Joint::rear_pitch) == "rear pitch");
    CHECK(asmkin::to_string(asmkin::Cylinder::front_pitch) == "front_pitch");
    CHECK(!std::string(ASMKIN_VERSION_STRING).empty());
}
