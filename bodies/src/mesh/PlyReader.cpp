#include "mesh/PlyReader.h"

#include <shellmuscle/Error.h>

#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace shellmuscle {

namespace {

enum class Type { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

struct Property {
    std::string name;
    bool isList = false;
    Type countType = Type::kUInt8;
    Type type = Type::kFloat32;
};

struct Element {
    std::string name;
    long long count = 0;
    std::vector<Property> properties;
};

int sizeOf(Type t) {
    switch (t) {
        case Type::kInt8:
        case Type::kUInt8:
            return 1;
        case Type::kInt16:
        case Type::kUInt16:
            return 2;
        case Type::kInt32:
        case Type::kUInt32:
        case Type::kFloat32:
            return 4;
        default:
            return 8;
    }
}

bool parseType(const std::string& word, Type& type) {
    static const std::pair<const char*, Type> names[] = {
        {"char", Type::kInt8},      {"int8", Type::kInt8},       {"uchar", Type::kUInt8},
        {"uint8", Type::kUInt8},    {"short", Type::kInt16},     {"int16", Type::kInt16},
        {"ushort", Type::kUInt16},  {"uint16", Type::kUInt16},   {"int", Type::kInt32},
        {"int32", Type::kInt32},    {"uint", Type::kUInt32},     {"uint32", Type::kUInt32},
        {"float", Type::kFloat32},  {"float32", Type::kFloat32}, {"double", Type::kFloat64},
        {"float64", Type::kFloat64}};
    for (const auto& [name, t] : names) {
        if (word == name) {
            type = t;
            return true;
        }
    }
    return false;
}

// Sequential reader of the data section, binary or ASCII.
class DataReader {
public:
    DataReader(const std::string& data, size_t begin, bool ascii, bool bigEndian,
               const std::string& path)
        : m_data(data), m_pos(begin), m_ascii(ascii), m_bigEndian(bigEndian), m_path(path) {}

    double read(Type type) {
        if (m_ascii)
            return readAscii();
        const int n = sizeOf(type);
        if (m_pos + n > m_data.size())
            throw Error("PLY file '" + m_path + "': unexpected end of the binary data");
        unsigned char bytes[8];
        std::memcpy(bytes, m_data.data() + m_pos, n);
        m_pos += n;
        const bool hostLittle = [] {
            const std::uint16_t one = 1;
            unsigned char first;
            std::memcpy(&first, &one, 1);
            return first == 1;
        }();
        if (m_bigEndian == hostLittle) {
            for (int i = 0; i < n / 2; ++i)
                std::swap(bytes[i], bytes[n - 1 - i]);
        }
        switch (type) {
            case Type::kInt8:
                return static_cast<double>(static_cast<std::int8_t>(bytes[0]));
            case Type::kUInt8:
                return static_cast<double>(bytes[0]);
            case Type::kInt16:
                return static_cast<double>(as<std::int16_t>(bytes));
            case Type::kUInt16:
                return static_cast<double>(as<std::uint16_t>(bytes));
            case Type::kInt32:
                return static_cast<double>(as<std::int32_t>(bytes));
            case Type::kUInt32:
                return static_cast<double>(as<std::uint32_t>(bytes));
            case Type::kFloat32:
                return static_cast<double>(as<float>(bytes));
            default:
                return as<double>(bytes);
        }
    }

private:
    template <class T>
    static T as(const unsigned char* bytes) {
        T value;
        std::memcpy(&value, bytes, sizeof(T));
        return value;
    }

    double readAscii() {
        while (m_pos < m_data.size() && std::isspace(static_cast<unsigned char>(m_data[m_pos])))
            ++m_pos;
        if (m_pos >= m_data.size())
            throw Error("PLY file '" + m_path + "': unexpected end of the ASCII data");
        const char* start = m_data.c_str() + m_pos;
        char* end = nullptr;
        const double value = std::strtod(start, &end);
        if (end == start) {
            throw Error("PLY file '" + m_path + "': expected a number in the data, found '" +
                        std::string(start, std::min<size_t>(20, m_data.size() - m_pos)) + "'");
        }
        m_pos += static_cast<size_t>(end - start);
        return value;
    }

    const std::string& m_data;
    size_t m_pos;
    bool m_ascii, m_bigEndian;
    const std::string& m_path;
};

}  // namespace

TriangleMesh readPlyFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error("Mesh file '" + path + "': cannot open it (missing or unreadable)");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string data = buffer.str();
    const std::string where = "PLY file '" + path + "': ";

    // Header: lines up to "end_header"; the binary data starts right after its line end.
    size_t pos = 0;
    auto nextLine = [&](std::string& line) {
        if (pos >= data.size())
            return false;
        size_t end = data.find('\n', pos);
        if (end == std::string::npos)
            end = data.size();
        line = data.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        pos = std::min(data.size(), end + 1);
        return true;
    };
    std::string line;
    if (!nextLine(line) || line != "ply")
        throw Error(where + "does not start with 'ply'");
    bool ascii = false, bigEndian = false, haveFormat = false, haveEnd = false;
    std::vector<Element> elements;
    while (nextLine(line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword.empty() || keyword == "comment" || keyword == "obj_info")
            continue;
        if (keyword == "end_header") {
            haveEnd = true;
            break;
        }
        if (keyword == "format") {
            std::string format;
            words >> format;
            if (format == "ascii") {
                ascii = true;
            } else if (format == "binary_little_endian") {
                bigEndian = false;
            } else if (format == "binary_big_endian") {
                bigEndian = true;
            } else {
                throw Error(where + "unknown format '" + format + "'");
            }
            haveFormat = true;
        } else if (keyword == "element") {
            Element e;
            if (!(words >> e.name >> e.count) || e.count < 0)
                throw Error(where + "malformed element line '" + line + "'");
            elements.push_back(e);
        } else if (keyword == "property") {
            if (elements.empty())
                throw Error(where + "property before any element: '" + line + "'");
            Property p;
            std::string first;
            words >> first;
            if (first == "list") {
                std::string countType, itemType;
                words >> countType >> itemType >> p.name;
                p.isList = true;
                if (!parseType(countType, p.countType) || !parseType(itemType, p.type))
                    throw Error(where + "unknown type in '" + line + "'");
            } else {
                words >> p.name;
                if (!parseType(first, p.type))
                    throw Error(where + "unknown type in '" + line + "'");
            }
            if (p.name.empty())
                throw Error(where + "property without a name: '" + line + "'");
            elements.back().properties.push_back(p);
        } else {
            throw Error(where + "unexpected header line '" + line + "'");
        }
    }
    if (!haveFormat || !haveEnd)
        throw Error(where + "header without " + std::string(haveFormat ? "end_header" : "format"));
    // every item of an element with properties takes at least a byte of the file: a larger count
    // is a corrupt header, refused before any memory is taken for it
    const long long bytesLeft = static_cast<long long>(data.size() - pos);
    for (const Element& e : elements)
        if (!e.properties.empty() && e.count > bytesLeft)
            throw Error(where + "element '" + e.name + "' claims " + std::to_string(e.count) +
                        " items, more than the " + std::to_string(bytesLeft) +
                        " bytes after the header can hold");

    DataReader reader(data, pos, ascii, bigEndian, path);
    std::vector<double> coordinates;
    std::vector<int> triangleIndices;
    long long numVertices = 0;
    bool haveFaces = false;
    std::vector<double> polygon;
    for (const Element& e : elements) {
        const bool isVertex = e.name == "vertex", isFace = e.name == "face";
        int coordinate[3] = {-1, -1, -1};
        int indexList = -1;
        for (size_t k = 0; k < e.properties.size(); ++k) {
            const Property& p = e.properties[k];
            if (isVertex && !p.isList && (p.name == "x" || p.name == "y" || p.name == "z"))
                coordinate[p.name[0] - 'x'] = static_cast<int>(k);
            if (isFace && p.isList && (p.name == "vertex_indices" || p.name == "vertex_index"))
                indexList = static_cast<int>(k);
        }
        if (isVertex && (coordinate[0] < 0 || coordinate[1] < 0 || coordinate[2] < 0))
            throw Error(where + "the vertex element lacks an x, y or z property");
        if (isFace && indexList < 0)
            throw Error(where + "the face element has no vertex_indices list");
        if (isVertex) {
            numVertices = e.count;
            coordinates.reserve(3 * static_cast<size_t>(e.count));
        }
        haveFaces = haveFaces || isFace;
        // an element without properties holds no data, whatever its count (found by fuzz_ply:
        // a count of 7.8e10 made an empty loop that ran for minutes)
        if (e.properties.empty())
            continue;
        double xyz[3] = {0, 0, 0};
        for (long long i = 0; i < e.count; ++i) {
            for (size_t k = 0; k < e.properties.size(); ++k) {
                const Property& p = e.properties[k];
                if (!p.isList) {
                    const double value = reader.read(p.type);
                    for (int c = 0; c < 3; ++c) {
                        if (isVertex && coordinate[c] == static_cast<int>(k))
                            xyz[c] = value;
                    }
                    continue;
                }
                const double countValue = reader.read(p.countType);
                if (!(countValue >= 0 && countValue < 1e6))
                    throw Error(where + "bad list length in element '" + e.name + "'");
                const int count = static_cast<int>(countValue);
                polygon.resize(count);
                for (int j = 0; j < count; ++j)
                    polygon[j] = reader.read(p.type);
                if (isFace && static_cast<int>(k) == indexList) {
                    for (int j = 0; j < count; ++j) {
                        if (!(polygon[j] >= 0 && polygon[j] < static_cast<double>(numVertices))) {
                            throw Error(where + "face " + std::to_string(i) + " has vertex index " +
                                        std::to_string(polygon[j]) + " out of range (" +
                                        std::to_string(numVertices) + " vertices)");
                        }
                    }
                    for (int j = 2; j < count; ++j) {
                        triangleIndices.push_back(static_cast<int>(polygon[0]));
                        triangleIndices.push_back(static_cast<int>(polygon[j - 1]));
                        triangleIndices.push_back(static_cast<int>(polygon[j]));
                    }
                }
            }
            if (isVertex)
                coordinates.insert(coordinates.end(), xyz, xyz + 3);
        }
    }
    if (numVertices == 0 || !haveFaces || triangleIndices.empty())
        throw Error(where + "contains no triangles");
    TriangleMesh mesh;
    mesh.source = path;
    mesh.vertices_m = Eigen::Map<const Eigen::Matrix3Xd>(coordinates.data(), 3,
                                                         static_cast<Eigen::Index>(numVertices));
    mesh.triangles = Eigen::Map<const Eigen::Matrix3Xi>(
        triangleIndices.data(), 3, static_cast<Eigen::Index>(triangleIndices.size() / 3));
    return mesh;
}

}  // namespace shellmuscle
