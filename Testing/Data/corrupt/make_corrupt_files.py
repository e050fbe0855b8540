"""Write the minimal reproducers of Testing/Data/corrupt (run once; the files are committed).

    BCC_BUILD_DIR=build /usr/bin/python3 Testing/Data/corrupt/make_corrupt_files.py

Each file is one class of hostile input the suite used to crash on, hang on or
read wrongly; Testing/Python/test_corrupt_files.py reads every one and expects
the clean error (or, for the *_ok files, the correct volume) listed there.
vti_appended_tag_doubled.vti is not made here: it is a case of the corruption generator (`Testing/Fuzz/bcc_fuzz.py`)
(seed 0, a doubled <AppendedData> line that made vtkXMLImageDataReader read a garbage
compression header and abort under an address-space limit), kept as it was found; so is
mha_key_case.mha (seed 7: "ComprEssedDataSize", a key MetaIO does not know because it
matches keys case-sensitively, so the stock reader zero-filled the volume).
"""
import gzip
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
DIMS = (3, 4, 5)
PAYLOAD = bytes(range(1, 61))


def put(name, data):
    with open(os.path.join(HERE, name), "wb") as stream:
        stream.write(data if isinstance(data, bytes) else data.encode())


def nrrd(fields, payload=PAYLOAD, magic="NRRD0004"):
    return (magic + "\n" + "".join("%s\n" % f for f in fields) + "\n").encode() + payload


GOOD = ["type: uchar", "dimension: 3", "sizes: 3 4 5", "spacings: 1 1 1", "encoding: raw"]


def replace(fields, old, new):
    return [new if f.startswith(old) else f for f in fields]


def main():
    # NRRD: a first axis of 3 is a spatial axis (vtkNrrdReader took it for components)
    put("nrrd_small_first_axis_ok.nrrd", nrrd(GOOD))
    put("nrrd_short_payload.nrrd", nrrd(GOOD, PAYLOAD[:-7]))
    put("nrrd_long_payload.nrrd", nrrd(GOOD, PAYLOAD + b"\x01" * 9))
    put("nrrd_gzip_short.nrrd", nrrd(replace(GOOD, "encoding", "encoding: gzip"),
                                      gzip.compress(PAYLOAD[:50])))
    put("nrrd_gzip_truncated.nrrd", nrrd(replace(GOOD, "encoding", "encoding: gzip"),
                                          gzip.compress(PAYLOAD)[:30]))
    put("nrrd_dimension5.nrrd", nrrd(replace(GOOD, "dimension", "dimension: 5")))
    put("nrrd_size_zero.nrrd", nrrd(replace(GOOD, "sizes", "sizes: 3 0 5")))
    put("nrrd_sizes_overflow.nrrd", nrrd(replace(GOOD, "sizes", "sizes: 2147483647 2147483647 4")))
    put("nrrd_type_block.nrrd", nrrd(replace(GOOD, "type", "type: block")))
    put("nrrd_nan_spacing.nrrd", nrrd(replace(GOOD, "spacings", "spacings: 1 nan 1")))
    put("nrrd_nul_header.nrrd", nrrd(replace(GOOD, "type", "type: uc\0har")))
    put("nrrd_inf_origin.nrrd", nrrd(GOOD + ["space origin: (0,inf,0)"]))
    # one gzip stream is the payload: a second member or trailing bytes were ignored
    gzipped = replace(GOOD, "encoding", "encoding: gzip")
    put("nrrd_gzip_two_members.nrrd", nrrd(gzipped, gzip.compress(PAYLOAD, mtime=0)
                                            + gzip.compress(b"\x07" * 9, mtime=0)))
    put("nrrd_gzip_trailing_garbage.nrrd", nrrd(gzipped, gzip.compress(PAYLOAD, mtime=0)
                                                 + b"garbage"))
    # a fixed-length kind on an axis of another length (read as 6 components of RGB)
    put("nrrd_kinds_rgb_six.nrrd", nrrd(["type: uchar", "dimension: 3", "sizes: 6 5 2",
                                         "kinds: RGB-color domain domain", "encoding: raw"]))
    # MetaImage
    head = ("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
            "ElementSpacing = 1 1 1\nOffset = 0 0 0\nDimSize = 3 4 5\nElementType = MET_UCHAR\n")
    local = "ElementDataFile = LOCAL\n"
    compressed = zlib.compress(PAYLOAD)
    # no CompressedDataSize: the stock reader zero-filled the volume
    put("mha_no_compressed_size.mha",
        (head.replace("NDims = 3", "CompressedData = True\nNDims = 3") + local).encode() + compressed)
    put("mha_unknown_key.mha", (head.replace("DimSize", "DimSise") + local).encode() + PAYLOAD)
    put("mha_string_type.mha", (head.replace("MET_UCHAR", "MET_STRING") + local).encode() + PAYLOAD)
    put("mha_zero_spacing.mha", (head.replace("ElementSpacing = 1 1 1", "ElementSpacing = 1 0 1")
                                 + local).encode() + PAYLOAD)
    put("mha_inf_origin.mha", (head.replace("Offset = 0 0 0", "Offset = 0 -inf 0") + local).encode()
        + PAYLOAD)
    put("mha_short_payload.mha", (head + local).encode() + PAYLOAD[:40])
    put("mha_ndims4.mha", (head.replace("NDims = 3", "NDims = 4").replace("3 4 5", "3 4 5 1")
                           + local).encode() + PAYLOAD)
    put("mha_channels0.mha", (head + "ElementNumberOfChannels = 0\n" + local).encode() + PAYLOAD)
    trailing = compressed + b"garbage"
    put("mha_zlib_trailing_garbage.mha",
        (head.replace("NDims = 3", "CompressedData = True\nCompressedDataSize = %d\nNDims = 3"
                      % len(trailing)) + local).encode() + trailing)
    # VTI: small files whose header claims a huge or broken volume
    def vti(whole="0 2 0 3 0 4", piece=None, origin="0 0 0", spacing="1 1 1", array_type="UInt8",
            values=" ".join(str(v) for v in PAYLOAD), field=""):
        piece = piece or whole
        return ('<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1" '
                'byte_order="LittleEndian" header_type="UInt32">\n'
                '  <ImageData WholeExtent="%s" Origin="%s" Spacing="%s">\n%s'
                '    <Piece Extent="%s">\n      <PointData Scalars="Scalars">\n'
                '        <DataArray type="%s" Name="Scalars" format="ascii">%s</DataArray>\n'
                '      </PointData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n'
                % (whole, origin, spacing, field, piece, array_type, values))
    put("vti_ascii_ok.vti", vti())
    put("vti_huge_extent.vti", vti(whole="0 1023 0 1023 0 511"))
    put("vti_inverted_extent.vti", vti(whole="0 2 3 0 0 4"))
    put("vti_extent_past_2_31.vti", vti(whole="0 2 0 3 0 4294967296"))
    put("vti_nan_origin.vti", vti(origin="0 nan 0"))
    put("vti_negative_spacing.vti", vti(spacing="1 -1 1"))
    put("vti_overflowing_bounds.vti", vti(spacing="1 1e308 1"))
    put("vti_string_array.vti", vti(array_type="String"))
    put("vti_short_ascii.vti", vti(values="1 2 3"))
    put("vti_no_point_data.vti", vti().replace(
        '        <DataArray type="UInt8" Name="Scalars" format="ascii">%s</DataArray>\n'
        % " ".join(str(v) for v in PAYLOAD), ""))
    put("vti_entity.vti", '<?xml version="1.0"?>\n<!DOCTYPE x [<!ENTITY a "aaaaaaaaaa">]>\n'
        + vti().split("\n", 1)[1])
    # 20,000 nested unknown elements inside <ImageData>: vtkXMLImageDataReader's parser
    # recursed once per level and overflowed its stack (info and convert ended by SIGSEGV)
    # appended raw data one byte short: the whitespace before </AppendedData> was read as
    # the last sample
    put("vti_appended_one_byte_short.vti",
        ('<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1" '
         'byte_order="LittleEndian" header_type="UInt32">\n'
         '  <ImageData WholeExtent="0 2 0 3 0 4" Origin="0 0 0" Spacing="1 1 1">\n'
         '    <Piece Extent="0 2 0 3 0 4">\n      <PointData Scalars="Scalars">\n'
         '        <DataArray type="UInt8" Name="Scalars" format="appended" offset="0"/>\n'
         '      </PointData>\n    </Piece>\n  </ImageData>\n'
         '  <AppendedData encoding="raw">\n   _').encode() + struct.pack("<I", 60) + PAYLOAD[:59]
        + b"\n  </AppendedData>\n</VTKFile>\n")
    put("vti_deep_nesting.vti", vti().replace("    <Piece", "<a>" * 20000 + "</a>" * 20000
                                              + "\n    <Piece", 1))
    lattice = ('    <FieldData>\n      <DataArray type="Int32" Name="BCCLattice" NumberOfTuples="1" '
               'format="ascii">%s</DataArray>\n    </FieldData>\n')
    put("vti_lattice_version2.vti", vti(spacing="1 1 0.5", field=lattice % "2"))
    put("vti_lattice_two_values.vti", vti(spacing="1 1 0.5", field=lattice.replace(
        'NumberOfTuples="1"', 'NumberOfTuples="1" NumberOfComponents="2"') % "1 1"))
    put("vti_lattice_ok.vti", vti(spacing="1 1 0.5", field=lattice % "1"))
    # raw + sidecar: values of the wrong type or size in the sidecar
    put("raw_sidecar_components_1e308.raw", PAYLOAD)
    put("raw_sidecar_components_1e308.raw.json",
        '{"format": "vtkbcc-raw", "version": 1, "lattice": "bcc", "dims": [3, 4, 5], '
        '"scalar_type": "uint8", "components": 1e308}\n')
    put("raw_sidecar_dims_nested.raw", PAYLOAD)
    put("raw_sidecar_dims_nested.raw.json",
        '{"format": "vtkbcc-raw", "version": 1, "lattice": "bcc", "dims": [[3], 4, 5], '
        '"scalar_type": "uint8"}\n')
    put("raw_sidecar_nan_spacing.raw", PAYLOAD)
    put("raw_sidecar_nan_spacing.raw.json",
        '{"format": "vtkbcc-raw", "version": 1, "lattice": "bcc", "dims": [3, 4, 5], '
        '"scalar_type": "uint8", "spacing": [1, NaN, 0.5]}\n')
    # sisl under another extension: sniffed by its magic number
    nx, ny, nz = 3, 3, 2
    anx, any_, anz = (nx + 2) // 2, (ny + 2) // 2, nz + 1
    put("sisl_named_bcc_ok.bcc", struct.pack("<I3iI3I", 0x42424343, nx, ny, nz, 0x53534c41,
                                             anx, any_, anz)
        + struct.pack("<%df" % (anx * any_ * anz), *range(1, anx * any_ * anz + 1)))


if __name__ == "__main__":
    main()
