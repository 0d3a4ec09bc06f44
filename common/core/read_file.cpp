#include "core/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/errors.hpp"
#include "core/language.hpp"

using ms::i18n::format;

namespace ms {

namespace {
const char* kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return N_("a folder");
    if (S_ISFIFO(mode)) return N_("a FIFO");
    if (S_ISCHR(mode) || S_ISBLK(mode)) return N_("a device");
    if (S_ISSOCK(mode)) return N_("a socket");
    return N_("not a regular file");
}
}  // namespace

InputFile::InputFile(const std::string& path, const std::string& what, std::uint64_t maxBytes)
    : path_(path), what_(what), maxBytes_(maxBytes) {
    // O_NONBLOCK: opening a FIFO with no writer returns at once (and fstat then refuses it);
    // on a regular file it changes nothing.
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw RuntimeError(format(_("cannot read {1} {2}: {3}"), {what, path, std::strerror(errno)}));
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
        const int err = errno;
        ::close(fd_);
        throw RuntimeError(format(_("cannot read {1} {2}: {3}"), {what, path, std::strerror(err)}));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd_);
        throw RuntimeError(
            format(_("{1} {2} is {3}: allowed a regular file"), {what, path, i18n::tr(kindOf(st.st_mode))}));
    }
    size_ = std::uint64_t(st.st_size);
    if (size_ > maxBytes_) {
        ::close(fd_);
        throw RuntimeError(
            format(_("{1} {2} is {3}: allowed at most {4}"), {what, path, byteSize(size_), byteSize(maxBytes_)}));
    }
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::readAt(std::uint64_t offset, void* out, std::size_t n) const {
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd_, static_cast<char*>(out) + got, n - got, off_t(offset + got));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) throw RuntimeError(format(_("cannot read {1} {2}: {3}"), {what_, path_, std::strerror(errno)}));
        if (r == 0) break;
        got += std::size_t(r);
    }
    return got;
}

std::string InputFile::readAll() const {
    // One byte past the cap tells a file that grew since fstat from one that did not.
    std::string data(std::size_t(size_ + 1), '\0');
    std::size_t got = readAt(0, data.data(), data.size());
    while (got == data.size()) {  // it grew: keep reading, up to one byte past the cap
        if (got > maxBytes_)
            throw RuntimeError(
                format(_("{1} {2} holds more than {3}: allowed at most {3}"), {what_, path_, byteSize(maxBytes_)}));
        data.resize(std::min<std::uint64_t>(maxBytes_ + 1, 2 * data.size()));
        got += readAt(got, data.data() + got, data.size() - got);
    }
    if (got > maxBytes_)
        throw RuntimeError(
            format(_("{1} {2} holds more than {3}: allowed at most {3}"), {what_, path_, byteSize(maxBytes_)}));
    data.resize(got);
    return data;
}

std::string readRegularFile(const std::string& path, const std::string& what, std::uint64_t maxBytes) {
    return InputFile(path, what, maxBytes).readAll();
}

std::string byteSize(std::uint64_t bytes) {
    if (bytes < 1000) return format(_("{1} bytes"), {std::to_string(bytes)});
    static const char* const kUnits[] = {N_("kB"), N_("MB"), N_("GB"), N_("TB")};
    double v = double(bytes) / 1000.0;
    int unit = 0;
    while (v >= 1000.0 && unit < 3) {
        v /= 1000.0;
        ++unit;
    }
    char text[32];
    if (v < 10.0 && v != double(long(v))) std::snprintf(text, sizeof text, "%.1f", v);
    else std::snprintf(text, sizeof text, "%.0f", v);
    for (char* c = text; *c; ++c)
        if (*c == '.') *c = i18n::decimalSeparator();
    return std::string(text) + " " + i18n::tr(kUnits[unit]);
}

std::string excerpt(const std::string& value, std::size_t maxChars) {
    std::string out;
    std::size_t chars = 0, i = 0;
    auto hex = [&](unsigned char c) {
        char buf[5];
        std::snprintf(buf, sizeof buf, "\\x%02X", c);
        out += buf;
    };
    while (i < value.size()) {
        if (chars == maxChars) return out + "…";
        const auto c = static_cast<unsigned char>(value[i]);
        // The length of a well-formed UTF-8 sequence starting here (0: not one).
        std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len > 1 && (i + len > value.size() || (c == 0xC0 || c == 0xC1 || c > 0xF4))) len = 0;
        for (std::size_t k = 1; k < len; ++k)
            if ((static_cast<unsigned char>(value[i + k]) >> 6) != 2) len = 0;
        if (len == 0 || c < 0x20 || c == 0x7F) {
            hex(c);
            ++i;
        } else if (len == 3 && c == 0xEF && static_cast<unsigned char>(value[i + 1]) == 0xBB &&
                   static_cast<unsigned char>(value[i + 2]) == 0xBF) {
            out += "\\uFEFF";  // the invisible byte-order mark, made visible
            i += 3;
        } else {
            out.append(value, i, len);
            i += len;
        }
        ++chars;
    }
    return out;
}

}  // namespace ms
