"""Print copies of the renders for report.pdf: each PNG or JPEG render scaled down to about
PRINT_DPI at the size the page prints it, as a JPEG in a scratch folder, so that the PDF does
not carry the lossless 1600 x 1200 originals (which stay untouched, and which report.html shows).
Charts (SVG) are vectors and pass through as they are."""

import dataclasses
import os
import pathlib

PRINT_DPI = 200
# The longest side a render is printed at [mm]: a run's section and (r, z) map stand side by
# side on its appendix page (2 x 86 mm of the 178 mm text width), bed views two to a row.
PRINT_LONG_SIDE_MM = 88.0
JPEG_QUALITY = 85
RENDER_GROUPS = ("sections", "axisymmetric", "bed_view", "paper_scale_maps")


def print_pixels():
    """The longest side of a print copy [px]."""
    return round(PRINT_LONG_SIDE_MM / 25.4 * PRINT_DPI)


def print_copy(study_dir, figure, scratch, name):
    """The Figure `figure` with its image replaced by a JPEG under `scratch` (a folder inside
    study_dir) of at most print_pixels() on its longest side; unchanged when it has no image
    or is not a bitmap."""
    from PIL import Image

    if figure is None or figure.src is None or not figure.src.lower().endswith(
            (".png", ".jpg", ".jpeg")):
        return figure
    root = pathlib.Path(study_dir)
    with Image.open(root / figure.src) as image:
        image.load()
        if image.mode in ("RGBA", "LA", "P"):
            image = image.convert("RGBA")
            flat = Image.new("RGB", image.size, "white")
            flat.paste(image, mask=image.getchannel("A"))
            image = flat
        elif image.mode != "RGB":
            image = image.convert("RGB")
        limit = print_pixels()
        if max(image.size) > limit:
            image.thumbnail((limit, limit), Image.LANCZOS)
        out = pathlib.Path(scratch) / f"{name}.jpg"
        image.save(out, "JPEG", quality=JPEG_QUALITY, optimize=True)
        size = image.size
    # The printed size follows the original's aspect; width and height only set the ratio.
    src = pathlib.Path(os.path.relpath(out, root)).as_posix()
    return dataclasses.replace(figure, src=src, width_px=size[0], height_px=size[1])


def print_figures(study_dir, figures, scratch):
    """The figures of resolve_figures() with every render replaced by its print copy."""
    out = dict(figures)
    for group in RENDER_GROUPS:
        out[group] = {name: print_copy(study_dir, fig, scratch, f"{group}-{k}")
                      for k, (name, fig) in enumerate(figures[group].items())}
    return out
