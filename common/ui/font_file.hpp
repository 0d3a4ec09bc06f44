// The UI font, checked before Dear ImGui's stb_truetype sees it. stb_truetype
// trusts every offset in a font: a truncated or corrupted file makes it read
// outside the buffer or hit an assertion (a crash, not an error message). So a
// font is accepted only when everything stb_truetype will read lies inside the
// file and has the shape it expects:
//   - a regular, readable, non-empty file (at most 64 MiB);
//   - a TrueType sfnt (version 0x00010000 or 'true'; not a collection, not CFF);
//   - a table directory inside the file, every table's offset + length inside it;
//   - the tables stb_truetype needs: cmap, head, hhea, hmtx, maxp, loca, glyf,
//     each long enough for the fields it reads;
//   - loca ascending and inside glyf; hmtx as long as hhea and maxp say;
//   - the cmap subtable stb_truetype picks in a format it supports (0, 4, 6, 12,
//     13), inside cmap, its search fields consistent, and every glyph it maps to
//     one the font has;
//   - every glyph's outline (points, flags, coordinates, components) inside its
//     loca extent, in a form stb_truetype handles, its box ordered and at most
//     8 line heights, composites acyclic and at most 8 levels deep;
//   - a glyph with an outline for every character the UI draws (neededCharacters():
//     a font with no Latin, such as DroidSansFallbackFull, would draw an empty panel).
// Table checksums are not checked: real fonts get them wrong, and they protect
// nothing a crafted file could not recompute.
#pragma once

#include <string>
#include <vector>

namespace ms::ui {

// Reads `path` and checks it. Throws RuntimeError, one line naming the file and
// what is wrong with it.
std::vector<unsigned char> readFontFile(const std::string& path);

// The structural check, then the glyphs: an empty string when `data` is a font
// stb_truetype can read safely and that draws every character of neededCharacters(),
// else what is wrong with it (the missing characters named, with their code points).
std::string fontProblem(const std::vector<unsigned char>& data);

// The height of a capital E of the font loaded 1 px high, as ImGui sizes a font (ascender to
// descender): a panel font of S px has capitals S * capHeightPerPx px high (0.626 for DejaVu
// Sans: 1493 / 2384 font units). 0 for a font fontProblem refuses.
float capHeightPerPx(const std::vector<unsigned char>& data);

// What the UI draws in both languages: printable ASCII, the French alphabet (accents,
// « », œ, the no-break spaces), the Greek letters and mathematical symbols of the panel.
std::vector<char32_t> neededCharacters();

}  // namespace ms::ui
