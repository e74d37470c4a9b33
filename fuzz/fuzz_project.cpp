// libFuzzer target: project files (*.offroad JSON): gui::readProject on the bytes as a file, and
// for what it accepts the areas and poses (gui::projectEdits) in a small UTM 34S frame. Bad input
// may only be refused (nullopt with a reason; the project's areas and poses skipped one by one);
// an exception, a crash or a sanitizer report is a finding.
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "gui/project_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const std::string path = fuzz::scratch_file(data, size, "input.offroad");
    gui::ProjectReadError error = gui::ProjectReadError::none;
    QString message;
    const auto project = gui::readProject(QString::fromStdString(path), &error, &message);
    if (!project) {
        if (error == gui::ProjectReadError::none || message.isEmpty()) {
            std::fprintf(stderr, "fuzz_project: refused without a reason\n");
            std::abort();
        }
        return 0;
    }
    const auto edits = gui::projectEdits(project->json, fuzz::utm34s_frame());
    for (const auto& area : edits.areas)
        if (area.ring_m.size() < 3) {
            std::fprintf(stderr, "fuzz_project: an area of fewer than 3 points was accepted\n");
            std::abort();
        }
    return 0;
}
