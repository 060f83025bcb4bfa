#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpReader.h>

#include <tinyxml2.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace shellmuscle {

namespace {

// Where a message points: the file and the line of the XML element.
struct Where {
    const std::string& source;
    int line;
};

[[noreturn]] void fail(const Where& where, const std::string& message) {
    std::ostringstream os;
    os << where.source;
    if (where.line > 0)
        os << ":" << where.line;
    os << ": " << message;
    throw Error(os.str());
}

enum class ScalarKind { SignedInt, UnsignedInt, Float };

struct ScalarType {
    std::string name;
    ScalarKind kind = ScalarKind::Float;
    int size = 0;  // bytes
};

bool findScalarType(const std::string& name, ScalarType& type) {
    static const ScalarType kTypes[] = {
        {"Int8", ScalarKind::SignedInt, 1},
        {"UInt8", ScalarKind::UnsignedInt, 1},
        {"Int16", ScalarKind::SignedInt, 2},
        {"UInt16", ScalarKind::UnsignedInt, 2},
        {"Int32", ScalarKind::SignedInt, 4},
        {"UInt32", ScalarKind::UnsignedInt, 4},
        {"Int64", ScalarKind::SignedInt, 8},
        {"UInt64", ScalarKind::UnsignedInt, 8},
        {"Float32", ScalarKind::Float, 4},
        {"Float64", ScalarKind::Float, 8},
        // Names written by old VTK versions.
        {"Char", ScalarKind::SignedInt, 1},
        {"UnsignedChar", ScalarKind::UnsignedInt, 1},
        {"Short", ScalarKind::SignedInt, 2},
        {"UnsignedShort", ScalarKind::UnsignedInt, 2},
        {"Int", ScalarKind::SignedInt, 4},
        {"UnsignedInt", ScalarKind::UnsignedInt, 4},
        {"Float", ScalarKind::Float, 4},
        {"Double", ScalarKind::Float, 8},
    };
    for (const auto& t : kTypes)
        if (t.name == name) {
            type = t;
            return true;
        }
    return false;
}

// File-wide settings from the <VTKFile> element and the appended data block.
struct FileSettings {
    std::string source;
    bool swapBytes = false;
    int headerSize = 4;  // bytes of each size field in binary headers
    bool zlib = false;
    bool hasAppended = false;
    bool appendedBase64 = false;
    std::string appended;  // the bytes (raw) or characters (base64) after the '_' marker
    int appendedLine = 0;
};

// Sequential reader of bytes from a binary block; both decoders below check every size.
class ByteReader {
public:
    virtual ~ByteReader() = default;
    /// Appends exactly n bytes to out, or returns false with `error` set.
    virtual bool read(std::size_t n, std::string& out, std::string& error) = 0;
    /// An upper bound of the bytes still available (to reject absurd sizes before allocating).
    virtual std::size_t getMaxRemaining() const = 0;
};

class RawReader : public ByteReader {
public:
    RawReader(const std::string& data, std::size_t begin) : m_data(data), m_pos(begin) {}
    bool read(std::size_t n, std::string& out, std::string& error) override {
        if (m_pos > m_data.size() || n > m_data.size() - m_pos) {
            error = "the appended data ends after " + std::to_string(m_data.size() - m_pos) +
                    " of " + std::to_string(n) + " bytes";
            return false;
        }
        out.append(m_data, m_pos, n);
        m_pos += n;
        return true;
    }
    std::size_t getMaxRemaining() const override {
        return m_pos <= m_data.size() ? m_data.size() - m_pos : 0;
    }

private:
    const std::string& m_data;
    std::size_t m_pos;
};

// Decodes base64 one 4-character quantum at a time, so that a header and data encoded as
// separate, individually padded streams (as VTK writes them) decode the same as one stream.
class Base64Reader : public ByteReader {
public:
    Base64Reader(const char* begin, const char* end) : m_pos(begin), m_end(end) {}

    bool read(std::size_t n, std::string& out, std::string& error) override {
        while (n > 0) {
            if (m_bufferPos == m_bufferSize && !decodeQuantum(error))
                return false;
            const std::size_t take = std::min<std::size_t>(n, m_bufferSize - m_bufferPos);
            out.append(reinterpret_cast<const char*>(m_buffer + m_bufferPos), take);
            m_bufferPos += take;
            n -= take;
        }
        return true;
    }
    std::size_t getMaxRemaining() const override {
        return static_cast<std::size_t>(m_end - m_pos) / 4 * 3 + 3;
    }

private:
    static int valueOf(char c) {
        if (c >= 'A' && c <= 'Z')
            return c - 'A';
        if (c >= 'a' && c <= 'z')
            return c - 'a' + 26;
        if (c >= '0' && c <= '9')
            return c - '0' + 52;
        if (c == '+')
            return 62;
        if (c == '/')
            return 63;
        return -1;
    }
    static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

    bool decodeQuantum(std::string& error) {
        char quantum[4];
        int count = 0;
        while (count < 4 && m_pos < m_end) {
            const char c = *m_pos++;
            if (isSpace(c))
                continue;
            if (c != '=' && valueOf(c) < 0) {
                char code[8];
                std::snprintf(code, sizeof code, "\\x%02x", static_cast<unsigned char>(c));
                error = std::string("invalid base64 character '") +
                        (std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c)
                                                                     : std::string(code)) +
                        "'";
                return false;
            }
            quantum[count++] = c;
        }
        if (count == 0) {
            error = "the base64 data ends too early";
            return false;
        }
        if (count < 4) {
            error = "the base64 data ends inside a 4-character group";
            return false;
        }
        int padding = 0;
        if (quantum[3] == '=')
            padding = quantum[2] == '=' ? 2 : 1;
        if (quantum[0] == '=' || quantum[1] == '=' || (quantum[2] == '=' && quantum[3] != '=')) {
            error = "misplaced '=' padding in the base64 data";
            return false;
        }
        std::uint32_t bits = 0;
        for (int i = 0; i < 4; ++i)
            bits =
                (bits << 6) | static_cast<std::uint32_t>(i < 4 - padding ? valueOf(quantum[i]) : 0);
        m_buffer[0] = static_cast<unsigned char>(bits >> 16);
        m_buffer[1] = static_cast<unsigned char>(bits >> 8);
        m_buffer[2] = static_cast<unsigned char>(bits);
        m_bufferSize = 3 - padding;
        m_bufferPos = 0;
        return true;
    }

    const char* m_pos;
    const char* m_end;
    unsigned char m_buffer[3] = {0, 0, 0};
    int m_bufferSize = 0;
    int m_bufferPos = 0;
};

void swapEach(std::string& bytes, int size) {
    if (size <= 1)
        return;
    for (std::size_t i = 0; i + size <= bytes.size(); i += size)
        std::reverse(bytes.begin() + i, bytes.begin() + i + size);
}

std::uint64_t readHeaderValue(const FileSettings& settings, const std::string& bytes,
                              std::size_t index) {
    std::string field = bytes.substr(index * settings.headerSize, settings.headerSize);
    if (settings.swapBytes)
        std::reverse(field.begin(), field.end());
    if (settings.headerSize == 4) {
        std::uint32_t v;
        std::memcpy(&v, field.data(), 4);
        return v;
    }
    std::uint64_t v;
    std::memcpy(&v, field.data(), 8);
    return v;
}

// Reads one binary data array (header + payload, zlib-compressed or not) of exactly
// `expectedBytes` bytes.
std::string readBinaryPayload(const FileSettings& settings, ByteReader& reader,
                              std::uint64_t expectedBytes, const Where& where,
                              const std::string& what) {
    std::string error;
    std::string header;
    if (!settings.zlib) {
        if (!reader.read(settings.headerSize, header, error))
            fail(where, what + ": binary header: " + error);
        const std::uint64_t n = readHeaderValue(settings, header, 0);
        if (n != expectedBytes)
            fail(where, what + ": the binary header says " + std::to_string(n) +
                            " bytes, expected " + std::to_string(expectedBytes));
        std::string payload;
        if (!reader.read(static_cast<std::size_t>(n), payload, error))
            fail(where, what + ": " + error);
        return payload;
    }

    // vtkZLibDataCompressor: [#blocks][block size][last block size][compressed sizes...].
    if (!reader.read(3 * settings.headerSize, header, error))
        fail(where, what + ": compression header: " + error);
    const std::uint64_t numBlocks = readHeaderValue(settings, header, 0);
    const std::uint64_t blockSize = readHeaderValue(settings, header, 1);
    const std::uint64_t lastBlockSize = readHeaderValue(settings, header, 2);
    if (numBlocks > reader.getMaxRemaining() / settings.headerSize)
        fail(where, what + ": the compression header announces " + std::to_string(numBlocks) +
                        " blocks, more than the data can hold");
    std::uint64_t total = 0;
    if (numBlocks > 0) {
        const std::uint64_t last = lastBlockSize == 0 ? blockSize : lastBlockSize;
        if (last > blockSize)
            fail(where, what + ": last block (" + std::to_string(last) +
                            " bytes) larger than the block size " + std::to_string(blockSize));
        if (blockSize > 0 && numBlocks - 1 > (expectedBytes / blockSize))
            fail(where, what + ": compressed blocks hold more than the expected " +
                            std::to_string(expectedBytes) + " bytes");
        total = (numBlocks - 1) * blockSize + last;
    }
    if (total != expectedBytes)
        fail(where, what + ": the compressed blocks hold " + std::to_string(total) +
                        " bytes, expected " + std::to_string(expectedBytes));
    // zlib cannot expand data more than about 1032 times: reject sizes the file cannot hold
    // before allocating them.
    if (total / 1100 > reader.getMaxRemaining())
        fail(where, what + ": " + std::to_string(total) +
                        " uncompressed bytes cannot come from the " +
                        std::to_string(reader.getMaxRemaining()) + " bytes of data left");
    std::string sizes;
    if (!reader.read(static_cast<std::size_t>(numBlocks * settings.headerSize), sizes, error))
        fail(where, what + ": compression header: " + error);

    std::string payload;
    payload.reserve(static_cast<std::size_t>(total));
    std::string block;
    for (std::uint64_t b = 0; b < numBlocks; ++b) {
        const std::uint64_t compressedSize = readHeaderValue(settings, sizes, b);
        if (compressedSize > reader.getMaxRemaining())
            fail(where, what + ": compressed block " + std::to_string(b) + " claims " +
                            std::to_string(compressedSize) + " bytes, the data ends before");
        block.clear();
        if (!reader.read(static_cast<std::size_t>(compressedSize), block, error))
            fail(where, what + ": compressed block " + std::to_string(b) + ": " + error);
        const std::uint64_t want =
            b + 1 == numBlocks ? (lastBlockSize == 0 ? blockSize : lastBlockSize) : blockSize;
        const std::size_t start = payload.size();
        payload.resize(start + static_cast<std::size_t>(want));
        uLongf produced = static_cast<uLongf>(want);
        const int status = uncompress(reinterpret_cast<Bytef*>(&payload[start]), &produced,
                                      reinterpret_cast<const Bytef*>(block.data()),
                                      static_cast<uLong>(block.size()));
        if (status != Z_OK || produced != want)
            fail(where, what + ": compressed block " + std::to_string(b) +
                            " is corrupt or truncated (zlib status " + std::to_string(status) +
                            ", " + std::to_string(produced) + " of " + std::to_string(want) +
                            " bytes)");
    }
    return payload;
}

// The value of type Stored at `bytes` (unaligned), widened to Wide.
template <class Stored, class Wide>
Wide readAs(const char* bytes) {
    Stored x;
    std::memcpy(&x, bytes, sizeof(Stored));
    return static_cast<Wide>(x);
}

// An integer of `size` bytes (1, 2, 4 or 8) at `bytes`, of the signedness of Int64.
template <class Int8, class Int16, class Int32, class Int64>
Int64 readInteger(const char* bytes, int size) {
    switch (size) {
        case 1:
            return readAs<Int8, Int64>(bytes);
        case 2:
            return readAs<Int16, Int64>(bytes);
        case 4:
            return readAs<Int32, Int64>(bytes);
        default:
            return readAs<Int64, Int64>(bytes);
    }
}

template <class T>
T convertScalar(const char* bytes, const ScalarType& type) {
    switch (type.kind) {
        case ScalarKind::Float:
            return type.size == 4 ? readAs<float, T>(bytes) : readAs<double, T>(bytes);
        case ScalarKind::SignedInt:
            return static_cast<T>(
                readInteger<std::int8_t, std::int16_t, std::int32_t, std::int64_t>(bytes,
                                                                                   type.size));
        case ScalarKind::UnsignedInt: {
            const std::uint64_t v =
                readInteger<std::uint8_t, std::uint16_t, std::uint32_t, std::uint64_t>(bytes,
                                                                                       type.size);
            // Indices above int64 range are rejected by the range checks of the caller.
            if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
                return static_cast<T>(-1);
            return static_cast<T>(v);
        }
    }
    return T();
}

const char* getText(const tinyxml2::XMLElement* e) {
    // GetText() is null for an empty element; treat it as empty text.
    const char* t = e->GetText();
    return t ? t : "";
}

// Reads the values of a <DataArray> (as double for points, int64 for indices).
template <class T>
std::vector<T> readDataArray(const FileSettings& settings, const tinyxml2::XMLElement* array,
                             std::size_t expectedCount, bool integerOnly, const std::string& what) {
    const Where where{settings.source, array->GetLineNum()};
    const char* typeName = array->Attribute("type");
    ScalarType type;
    if (!typeName)
        fail(where, what + ": DataArray without a type attribute");
    if (!findScalarType(typeName, type))
        fail(where, what + ": unsupported DataArray type '" + std::string(typeName) + "'");
    if (integerOnly && type.kind == ScalarKind::Float)
        fail(where, what + ": must have an integer type, not " + type.name);
    const char* formatAttr = array->Attribute("format");
    const std::string format = formatAttr ? formatAttr : "ascii";

    std::vector<T> values;
    if (format == "ascii") {
        const char* p = getText(array);
        // Each value takes at least two characters: never reserve more than the text can hold.
        values.reserve(std::min(expectedCount, std::strlen(p) / 2 + 1));
        while (true) {
            while (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')
                ++p;
            if (*p == '\0')
                break;
            char* endp = nullptr;
            errno = 0;
            T value;
            if (type.kind == ScalarKind::Float) {
                const double v = std::strtod(p, &endp);
                value = static_cast<T>(v);
            } else {
                const long long v = std::strtoll(p, &endp, 10);
                value = static_cast<T>(v);
            }
            if (endp == p || errno == ERANGE ||
                (*endp != '\0' && *endp != ' ' && *endp != '\n' && *endp != '\r' &&
                 *endp != '\t')) {
                std::string token(p, std::strcspn(p, " \n\r\t"));
                fail(where, what + ": value " + std::to_string(values.size()) + " '" +
                                token.substr(0, 40) + "' is not a valid " + type.name);
            }
            if (values.size() == expectedCount)
                fail(where, what + ": more than the expected " + std::to_string(expectedCount) +
                                " values");
            values.push_back(value);
            p = endp;
        }
        if (values.size() != expectedCount)
            fail(where, what + ": " + std::to_string(values.size()) + " values, expected " +
                            std::to_string(expectedCount));
        return values;
    }

    const std::uint64_t expectedBytes = static_cast<std::uint64_t>(expectedCount) * type.size;
    std::string payload;
    if (format == "binary") {
        const char* text = getText(array);
        Base64Reader reader(text, text + std::strlen(text));
        payload = readBinaryPayload(settings, reader, expectedBytes, where, what);
    } else if (format == "appended") {
        if (!settings.hasAppended)
            fail(where, what + ": format=\"appended\" but the file has no <AppendedData>");
        std::int64_t offset = -1;
        if (array->QueryInt64Attribute("offset", &offset) != tinyxml2::XML_SUCCESS || offset < 0)
            fail(where, what + ": appended DataArray without a valid offset attribute");
        if (static_cast<std::uint64_t>(offset) > settings.appended.size())
            fail(where, what + ": offset " + std::to_string(offset) +
                            " lies beyond the appended data (" +
                            std::to_string(settings.appended.size()) + " bytes)");
        if (settings.appendedBase64) {
            const char* begin = settings.appended.data() + offset;
            Base64Reader reader(begin, settings.appended.data() + settings.appended.size());
            payload = readBinaryPayload(settings, reader, expectedBytes, where, what);
        } else {
            RawReader reader(settings.appended, static_cast<std::size_t>(offset));
            payload = readBinaryPayload(settings, reader, expectedBytes, where, what);
        }
    } else {
        fail(where, what + ": unsupported DataArray format '" + format + "'");
    }
    if (settings.swapBytes)
        swapEach(payload, type.size);
    values.resize(expectedCount);
    for (std::size_t i = 0; i < expectedCount; ++i)
        values[i] = convertScalar<T>(payload.data() + i * type.size, type);
    return values;
}

const tinyxml2::XMLElement* findNamedArray(const tinyxml2::XMLElement* parent, const char* name) {
    for (auto* a = parent->FirstChildElement("DataArray"); a;
         a = a->NextSiblingElement("DataArray")) {
        const char* n = a->Attribute("Name");
        if (n && std::strcmp(n, name) == 0)
            return a;
    }
    return nullptr;
}

std::size_t readCount(const FileSettings& settings, const tinyxml2::XMLElement* piece,
                      const char* attribute) {
    const char* text = piece->Attribute(attribute);
    if (!text)
        return 0;
    char* endp = nullptr;
    errno = 0;
    const long long v = std::strtoll(text, &endp, 10);
    if (endp == text || *endp != '\0' || errno == ERANGE || v < 0)
        fail({settings.source, piece->GetLineNum()},
             std::string("attribute ") + attribute + "=\"" + text + "\" is not a count");
    // A count larger than the file could possibly describe is an error, not an allocation.
    if (static_cast<unsigned long long>(v) > (1ull << 40))
        fail({settings.source, piece->GetLineNum()},
             std::string("attribute ") + attribute + " = " + text + " is absurdly large");
    return static_cast<std::size_t>(v);
}

// Reads the cells of a <Polys> or <Strips> element into vertex lists (begin, end) pairs.
void readCells(const FileSettings& settings, const tinyxml2::XMLElement* cells,
               std::size_t numCells, const std::string& what, std::vector<std::int64_t>& conn,
               std::vector<std::int64_t>& begins, std::vector<std::int64_t>& ends) {
    const Where where{settings.source, cells->GetLineNum()};
    const auto* offsetsArray = findNamedArray(cells, "offsets");
    const auto* connArray = findNamedArray(cells, "connectivity");
    if (!offsetsArray || !connArray)
        fail(where, what + ": needs DataArrays named 'connectivity' and 'offsets'");

    // VTK's XML writer stores each cell's end; some writers add a leading 0. Accept both.
    std::vector<std::int64_t> offsets;
    std::size_t count = numCells;
    {
        // The number of values decides the convention, so count them first for ascii data.
        const char* fmt = offsetsArray->Attribute("format");
        if (!fmt || std::string(fmt) == "ascii") {
            std::istringstream is(getText(offsetsArray));
            std::string token;
            std::size_t n = 0;
            while (is >> token)
                ++n;
            if (n == numCells + 1)
                count = numCells + 1;
        } else if (offsetsArray->Attribute("NumberOfTuples")) {
            std::int64_t tuples = 0;
            if (offsetsArray->QueryInt64Attribute("NumberOfTuples", &tuples) ==
                    tinyxml2::XML_SUCCESS &&
                tuples == static_cast<std::int64_t>(numCells) + 1)
                count = numCells + 1;
        }
    }
    offsets = readDataArray<std::int64_t>(settings, offsetsArray, count, true, what + " offsets");
    std::int64_t start = 0;
    std::size_t first = 0;
    if (count == numCells + 1) {
        if (offsets[0] != 0)
            fail({settings.source, offsetsArray->GetLineNum()},
                 what + " offsets: " + std::to_string(numCells + 1) + " values must start with 0");
        first = 1;
    }
    for (std::size_t i = first; i < offsets.size(); ++i) {
        if (offsets[i] < start)
            fail({settings.source, offsetsArray->GetLineNum()},
                 what + " offsets: value " + std::to_string(i) + " (" + std::to_string(offsets[i]) +
                     ") is smaller than the previous one");
        start = offsets[i];
    }
    const std::size_t connCount = offsets.empty() ? 0 : static_cast<std::size_t>(offsets.back());
    conn =
        readDataArray<std::int64_t>(settings, connArray, connCount, true, what + " connectivity");
    start = 0;
    for (std::size_t i = first; i < offsets.size(); ++i) {
        begins.push_back(start);
        ends.push_back(offsets[i]);
        start = offsets[i];
    }
}

void parsePiece(const FileSettings& settings, const tinyxml2::XMLElement* piece,
                std::vector<Eigen::Vector3d>& vertices, std::vector<Eigen::Vector3i>& triangles,
                double scale) {
    const Where where{settings.source, piece->GetLineNum()};
    const std::size_t numPoints = readCount(settings, piece, "NumberOfPoints");
    const std::size_t numPolys = readCount(settings, piece, "NumberOfPolys");
    const std::size_t numStrips = readCount(settings, piece, "NumberOfStrips");
    if (numPoints > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        fail(where, "too many points for a TriangleMesh");
    const int base = static_cast<int>(vertices.size());

    if (numPoints > 0) {
        const auto* points = piece->FirstChildElement("Points");
        if (!points)
            fail(where, "NumberOfPoints=" + std::to_string(numPoints) + " but no <Points>");
        const auto* array = points->FirstChildElement("DataArray");
        if (!array)
            fail({settings.source, points->GetLineNum()}, "<Points> without a DataArray");
        int components = 1;
        array->QueryIntAttribute("NumberOfComponents", &components);
        if (components != 3)
            fail({settings.source, array->GetLineNum()},
                 "Points must have NumberOfComponents=\"3\", not " + std::to_string(components));
        const std::vector<double> xyz =
            readDataArray<double>(settings, array, 3 * numPoints, false, "Points");
        for (std::size_t i = 0; i < numPoints; ++i) {
            const Eigen::Vector3d p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
            if (!p.allFinite())
                fail({settings.source, array->GetLineNum()},
                     "point " + std::to_string(i) + " is not finite");
            vertices.push_back(scale * p);
        }
    }

    const auto checkIndex = [&](std::int64_t v, const tinyxml2::XMLElement* cells,
                                const std::string& what, std::size_t cell) {
        if (v < 0 || static_cast<std::uint64_t>(v) >= numPoints)
            fail({settings.source, cells->GetLineNum()},
                 what + " cell " + std::to_string(cell) + " refers to point " + std::to_string(v) +
                     ", but the piece has " + std::to_string(numPoints) + " points");
        return base + static_cast<int>(v);
    };

    // The cells of the block `tag` (Polys or Strips), each of at least 3 points: addCell(n,
    // vertex) gets a cell's size and vertex(k), the checked global index of its point k.
    const auto forEachCell = [&](const std::string& tag, std::size_t count, const char* noun,
                                 const auto& addCell) {
        const auto* cells = piece->FirstChildElement(tag.c_str());
        if (!cells)
            fail(where, "NumberOf" + tag + "=" + std::to_string(count) + " but no <" + tag + ">");
        std::vector<std::int64_t> conn, begins, ends;
        readCells(settings, cells, count, tag, conn, begins, ends);
        for (std::size_t c = 0; c < begins.size(); ++c) {
            const std::int64_t n = ends[c] - begins[c];
            if (n < 3)
                fail({settings.source, cells->GetLineNum()},
                     tag + " cell " + std::to_string(c) + " has " + std::to_string(n) +
                         " vertices; a " + noun + " needs at least 3");
            addCell(n,
                    [&](std::int64_t k) { return checkIndex(conn[begins[c] + k], cells, tag, c); });
        }
    };
    if (numPolys > 0)
        forEachCell("Polys", numPolys, "polygon", [&](std::int64_t n, const auto& vertex) {
            const int v0 = vertex(0);
            for (std::int64_t k = 1; k + 1 < n; ++k)
                triangles.emplace_back(v0, vertex(k), vertex(k + 1));
        });
    if (numStrips > 0)
        forEachCell("Strips", numStrips, "strip", [&](std::int64_t n, const auto& vertex) {
            for (std::int64_t k = 0; k + 2 < n; ++k) {
                const int a = vertex(k), b = vertex(k + 1), d = vertex(k + 2);
                // Every second triangle of a strip is wound the other way round.
                if (k % 2 == 0)
                    triangles.emplace_back(a, b, d);
                else
                    triangles.emplace_back(b, a, d);
            }
        });
}

}  // namespace

TriangleMesh parseVtpPolyData(const std::string& fileContents, const std::string& source,
                              double scale) {
    if (!(scale > 0) || !std::isfinite(scale))
        throw Error(source + ": the scale factor must be positive and finite, got " +
                    std::to_string(scale));
    FileSettings settings;
    settings.source = source;

    // Raw appended data is binary and cannot go through the XML parser: cut it out first.
    std::string xmlText = fileContents;
    const std::size_t appendedTag = fileContents.find("<AppendedData");
    if (appendedTag != std::string::npos) {
        const std::size_t tagEnd = fileContents.find('>', appendedTag);
        const std::size_t underscore =
            tagEnd == std::string::npos ? std::string::npos : fileContents.find('_', tagEnd);
        const std::size_t closing = fileContents.rfind("</AppendedData>");
        if (tagEnd == std::string::npos || underscore == std::string::npos ||
            closing == std::string::npos || closing < underscore) {
            const int line =
                1 + static_cast<int>(
                        std::count(fileContents.begin(), fileContents.begin() + appendedTag, '\n'));
            fail({source, line}, "<AppendedData> without the '_' marker or closing tag");
        }
        settings.hasAppended = true;
        settings.appendedLine = 1 + static_cast<int>(std::count(
                                        fileContents.begin(), fileContents.begin() + tagEnd, '\n'));
        settings.appended = fileContents.substr(underscore + 1, closing - underscore - 1);
        xmlText = fileContents.substr(0, underscore) + fileContents.substr(closing);
    }

    tinyxml2::XMLDocument doc;
    if (doc.Parse(xmlText.data(), xmlText.size()) != tinyxml2::XML_SUCCESS)
        fail({source, doc.ErrorLineNum()},
             std::string("not valid XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
    const auto* root = doc.FirstChildElement("VTKFile");
    if (!root)
        fail({source, 0}, "no <VTKFile> root element: not a VTK XML file");
    const Where rootWhere{source, root->GetLineNum()};
    const char* type = root->Attribute("type");
    if (!type || std::string(type) != "PolyData")
        fail(rootWhere,
             std::string("VTKFile type is '") + (type ? type : "") + "', expected 'PolyData'");
    if (const char* order = root->Attribute("byte_order")) {
        const bool bigEndianFile = std::string(order) == "BigEndian";
        if (!bigEndianFile && std::string(order) != "LittleEndian")
            fail(rootWhere, std::string("unknown byte_order '") + order + "'");
        const std::uint16_t probe = 1;
        unsigned char firstByte;
        std::memcpy(&firstByte, &probe, 1);
        const bool bigEndianHost = firstByte == 0;
        settings.swapBytes = bigEndianFile != bigEndianHost;
    }
    if (const char* header = root->Attribute("header_type")) {
        if (std::string(header) == "UInt64")
            settings.headerSize = 8;
        else if (std::string(header) != "UInt32")
            fail(rootWhere, std::string("unsupported header_type '") + header + "'");
    }
    if (const char* compressor = root->Attribute("compressor")) {
        if (std::string(compressor) == "vtkZLibDataCompressor")
            settings.zlib = true;
        else if (*compressor != '\0')
            fail(rootWhere, std::string("unsupported compressor '") + compressor +
                                "' (only vtkZLibDataCompressor)");
    }
    if (settings.hasAppended) {
        const auto* appended = root->FirstChildElement("AppendedData");
        const char* encoding = appended ? appended->Attribute("encoding") : nullptr;
        if (!encoding || std::string(encoding) == "raw")
            settings.appendedBase64 = false;
        else if (std::string(encoding) == "base64")
            settings.appendedBase64 = true;
        else
            fail({source, settings.appendedLine},
                 std::string("unsupported AppendedData encoding '") + encoding + "'");
    }

    const auto* polyData = root->FirstChildElement("PolyData");
    if (!polyData)
        fail(rootWhere, "no <PolyData> element");
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;
    int pieces = 0;
    for (auto* piece = polyData->FirstChildElement("Piece"); piece;
         piece = piece->NextSiblingElement("Piece")) {
        parsePiece(settings, piece, vertices, triangles, scale);
        ++pieces;
    }
    if (pieces == 0)
        fail({source, polyData->GetLineNum()}, "<PolyData> has no <Piece>");

    TriangleMesh mesh;
    mesh.source = source;
    mesh.vertices_m.resize(3, static_cast<Eigen::Index>(vertices.size()));
    for (std::size_t i = 0; i < vertices.size(); ++i)
        mesh.vertices_m.col(static_cast<Eigen::Index>(i)) = vertices[i];
    mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
    for (std::size_t i = 0; i < triangles.size(); ++i)
        mesh.triangles.col(static_cast<Eigen::Index>(i)) = triangles[i];
    return mesh;
}

TriangleMesh readVtpPolyData(const std::string& path, double scale) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path + ": cannot open the VTK PolyData file");
    std::ostringstream contents;
    contents << in.rdbuf();
    if (in.bad())
        throw Error(path + ": read error");
    const std::string text = contents.str();
    if (text.empty())
        throw Error(path + ": the file is empty");
    return parseVtpPolyData(text, path, scale);
}

}  // namespace shellmuscle
