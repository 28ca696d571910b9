/* FreeType's LCD bitmaps for casteljau's LCD test (tests/fixtures/freetype/lcd.txt): the
 * ClearType-style renderer with its default FIR filter, which needs a FreeType built with
 * FT_CONFIG_OPTION_SUBPIXEL_RENDERING (Debian's is; the one bundled with freetype-py renders
 * "Harmony" LCD instead and has no filter). Generated once and committed, never at test time.
 *
 *   apt-get install libfreetype-dev
 *   gcc -O2 tools/freetype_lcd.c $(pkg-config --cflags --libs freetype2) -o /tmp/freetype_lcd
 *   /tmp/freetype_lcd > tests/fixtures/freetype/lcd.txt
 *
 * One line per bitmap, tab-separated: font, px, character, mode (rgb: FT_RENDER_MODE_LCD,
 * vrgb: FT_RENDER_MODE_LCD_V, rgb-unfiltered: FT_RENDER_MODE_LCD with FT_LCD_FILTER_NONE),
 * bitmap_left, bitmap_top (y-up), width in bytes, then the rows as hex, comma-separated. The
 * glyphs are loaded unhinted (FT_LOAD_NO_HINTING).
 */
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_LCD_FILTER_H
#include <stdio.h>

static const char *FONTS[][2] = {
    {"DejaVuSans", "fonts/DejaVuSans.ttf"},
    {"NotoSans", "tests/fixtures/svg-suite/fonts/NotoSans-Regular.ttf"},
};
static const char TEXT[] = "HIlnmoaesx0E";
static const int SIZES[] = {12, 16, 24};

int main(void) {
    FT_Library lib;
    if (FT_Init_FreeType(&lib)) return 1;
    FT_Int major, minor, patch;
    FT_Library_Version(lib, &major, &minor, &patch);
    printf("# FreeType %d.%d.%d (ClearType-style LCD), written by tools/freetype_lcd.c\n", major,
           minor, patch);
    for (int f = 0; f < 2; f++) {
        FT_Face face;
        if (FT_New_Face(lib, FONTS[f][1], 0, &face)) return 2;
        for (int s = 0; s < 3; s++) {
            FT_Set_Pixel_Sizes(face, 0, SIZES[s]);
            for (const char *c = TEXT; *c; c++) {
                const char *modes[] = {"rgb", "vrgb", "rgb-unfiltered"};
                for (int m = 0; m < 3; m++) {
                    if (FT_Library_SetLcdFilter(lib, m == 2 ? FT_LCD_FILTER_NONE : FT_LCD_FILTER_DEFAULT))
                        return 3;
                    if (FT_Load_Char(face, *c, FT_LOAD_NO_HINTING)) return 4;
                    if (FT_Render_Glyph(face->glyph, m == 1 ? FT_RENDER_MODE_LCD_V : FT_RENDER_MODE_LCD))
                        return 5;
                    FT_Bitmap *b = &face->glyph->bitmap;
                    printf("%s\t%d\t%c\t%s\t%d\t%d\t%u\t", FONTS[f][0], SIZES[s], *c, modes[m],
                           face->glyph->bitmap_left, face->glyph->bitmap_top, b->width);
                    for (unsigned y = 0; y < b->rows; y++) {
                        if (y) putchar(',');
                        for (unsigned x = 0; x < b->width; x++)
                            printf("%02x", b->buffer[y * b->pitch + x]);
                    }
                    putchar('\n');
                }
            }
        }
    }
    return 0;
}
