"""Makes private (N_PEXT) every defined global symbol of Mach-O objects that an exported-symbols
list does not name: what ld64's -exported_symbols_list does, for zig's Mach-O linker, which does
not take that option (scripts/zig-cc calls this before it links).

    python macho_hide.py <exported symbols list> <out dir> <object.o>...

Writes each object, changed, to <out dir> and prints the new paths, one a line. Objects inside
archives (.rlib, .a) are left alone: the test of the shipped dylibs' exports catches a leak there."""

import pathlib
import struct
import sys

MH_MAGIC_64 = 0xFEEDFACF
LC_SYMTAB = 0x2
N_STAB, N_PEXT, N_TYPE, N_EXT, N_SECT = 0xE0, 0x10, 0x0E, 0x01, 0x0E


def hide(data: bytearray, keep: set) -> int:
    """Sets N_PEXT on the defined globals of one 64-bit little-endian Mach-O object not in `keep`;
    returns how many."""
    magic, _, _, filetype, ncmds = struct.unpack_from("<IiiII", data, 0)
    if magic != MH_MAGIC_64 or filetype != 1:
        raise ValueError("not a 64-bit little-endian Mach-O object (MH_OBJECT)")
    offset, hidden = 32, 0
    for _ in range(ncmds):
        cmd, size = struct.unpack_from("<II", data, offset)
        if cmd == LC_SYMTAB:
            symoff, nsyms, stroff, _ = struct.unpack_from("<IIII", data, offset + 8)
            for k in range(nsyms):
                at = symoff + 16 * k
                strx, n_type = struct.unpack_from("<IB", data, at)
                if n_type & N_STAB or n_type & N_TYPE != N_SECT or not n_type & N_EXT or n_type & N_PEXT:
                    continue
                end = data.index(b"\0", stroff + strx)
                if data[stroff + strx : end].decode() not in keep:
                    data[at + 4] = n_type | N_PEXT
                    hidden += 1
        offset += size
    return hidden


def main(listing, out, *objects):
    keep = {line.strip() for line in pathlib.Path(listing).read_text().splitlines() if line.strip()}
    out = pathlib.Path(out)
    for k, path in enumerate(objects):
        data = bytearray(pathlib.Path(path).read_bytes())
        hide(data, keep)
        copy = out / f"{k}-{pathlib.Path(path).name}"
        copy.write_bytes(data)
        print(copy)


if __name__ == "__main__":
    main(*sys.argv[1:])
