#pragma once
/// @file
/// Reader for VTK XML PolyData files (.vtp), the mesh format of OpenSim models.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <string>

namespace shellmuscle {

/// Reads the surface of a VTK XML PolyData file into a triangle mesh.
///
/// Supported: every `<Piece>` of the file (concatenated); `Points` as Float32/Float64 (or any
/// integer type); `Polys` (triangulated as fans from their first vertex) and `Strips` (split
/// into triangles with alternating orientation so that all keep the strip's orientation);
/// `connectivity`/`offsets` as any VTK integer type (Int8..UInt64); offsets given as cell ends
/// (VTK's XML convention) or with a leading 0; `format` ascii, binary (inline base64) and
/// appended (raw or base64 encoding); `header_type` UInt32 (default) and UInt64;
/// `compressor="vtkZLibDataCompressor"` or none; `byte_order` LittleEndian or BigEndian.
/// Verts and Lines, point and cell data (normals, scalars) are ignored.
///
/// @param path  file to read
/// @param scale factor applied to every point (e.g. 0.001 for a file in mm); must be > 0
/// @returns vertices (in the file's units times `scale`) and triangles; `source` is `path`
/// @throws shellmuscle::Error naming the file, the line of the offending element and what is
///         wrong: missing file, bad XML, unsupported compressor or type, bad base64, truncated
///         or corrupt compressed blocks, sizes that disagree with NumberOfPoints/NumberOfPolys,
///         vertex indices out of range, cells with fewer than 3 vertices, non-finite points.
TriangleMesh readVtpPolyData(const std::string& path, double scale = 1.0);

/// Same as readVtpPolyData() for a file's contents already in memory; `source` names the data
/// in messages and in the returned mesh.
TriangleMesh parseVtpPolyData(const std::string& fileContents, const std::string& source,
                              double scale = 1.0);

}  // namespace shellmuscle
