// `mathsynth --chapter ID ...`: the host, every chapter's demo linked into this program (the
// table of their MATHSYNTH_DEMO entries is written by chooser/CMakeLists.txt, in course order).
#include <vector>

#include "app/demo.hpp"
#include "hosted_demos.inc"

int runHostedChapters(int argc, char** argv) {
    const std::vector<ms::DemoEntry> kEntries = {MATHSYNTH_HOSTED_ENTRIES};
    return ms::runHosted(kEntries, argc, argv, &ms::exercise::openSession);
}
