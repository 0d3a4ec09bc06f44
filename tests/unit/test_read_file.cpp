// The bounded reader (core/read_file): a regular file only, a cap on its size, a FIFO
// refused at once instead of waited on; and excerpt(), which makes a hostile value
// printable and short for a one-line error.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/read_file.hpp"
#include "process.hpp"

namespace {

std::string refusal(const std::string& path, std::uint64_t cap) {
    try {
        ms::readRegularFile(path, "test file", cap);
    } catch (const ms::RuntimeError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

TEST(ReadFile, AcceptsARegularFileUpToItsCap) {
    const std::string path = ms::test::outputDir("read-file") + "/ten.txt";
    std::ofstream(path) << "0123456789";
    EXPECT_EQ(ms::readRegularFile(path, "test file", 10), "0123456789");
    EXPECT_EQ(refusal(path, 9), "test file " + path + " is 10 bytes: allowed at most 9 bytes");
}

TEST(ReadFile, RefusesAFolderADeviceAndAMissingFile) {
    const std::string dir = ms::test::outputDir("read-file");
    EXPECT_EQ(refusal(dir, 100), "test file " + dir + " is a folder: allowed a regular file");
    EXPECT_EQ(refusal("/dev/zero", 100), "test file /dev/zero is a device: allowed a regular file");
    EXPECT_NE(refusal(dir + "/missing", 100).find("No such file"), std::string::npos);
}

// Before the fix an ifstream on a FIFO waited for a writer: the helper thread opens the FIFO
// after 3 s (so a regression fails on the clock instead of hanging the suite).
TEST(ReadFile, RefusesAFifoAtOnce) {
    const std::string fifo = ms::test::outputDir("read-file") + "/fifo";
    ::unlink(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::thread writer([&] {
        std::this_thread::sleep_for(std::chrono::seconds(3));
        const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) ::close(fd);
    });
    const auto t0 = std::chrono::steady_clock::now();
    const std::string why = refusal(fifo, 100);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writer.join();
    EXPECT_EQ(why, "test file " + fifo + " is a FIFO: allowed a regular file");
    EXPECT_LT(seconds, 1.0);
}

TEST(ReadFile, SizesAreWrittenForPeople) {
    EXPECT_EQ(ms::byteSize(12), "12 bytes");
    EXPECT_EQ(ms::byteSize(1200), "1.2 kB");
    EXPECT_EQ(ms::byteSize(16000000), "16 MB");
    EXPECT_EQ(ms::byteSize(1234567890), "1.2 GB");
}

TEST(ReadFile, ExcerptsAreShortPrintableAndOneLine) {
    EXPECT_EQ(ms::excerpt("0.5"), "0.5");
    EXPECT_EQ(ms::excerpt(std::string(50'000'000, '9')), std::string(60, '9') + "…");
    EXPECT_EQ(ms::excerpt(std::string("1\0" "2", 3)), "1\\x002");
    EXPECT_EQ(ms::excerpt("a\nb\tc\x1b[31m"), "a\\x0Ab\\x09c\\x1B[31m");
    EXPECT_EQ(ms::excerpt("\xEF\xBB\xBF[x]"), "\\uFEFF[x]");
    EXPECT_EQ(ms::excerpt("\xFF\xC3"), "\\xFF\\xC3");  // not UTF-8: bytes, not a broken character
    // UTF-8 is kept, counted in characters and never cut inside one.
    EXPECT_EQ(ms::excerpt("αβγδ", 2), "αβ…");
    EXPECT_EQ(ms::excerpt("é à"), "é à");
}
