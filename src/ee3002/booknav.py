"""The book's navigation: what it depends on, and whether a build shows it right.

Sphinx re-writes only the pages whose sources changed, so after a new
``_toc.yml`` entry, a changed ``_config.yml`` or a renamed page, the other
pages keep their old sidebar and "next" links.  ``./dev build`` therefore
compares :func:`fingerprint` with the one stored by the previous build and
rebuilds every page (``jupyter-book build --all``; notebook execution stays
cached) when it differs; :func:`problems` checks a built site against the
table of contents (``tests/test_notebooks.py`` runs it).

The execution cache is keyed on a notebook's code only, so a page whose
notebook is unchanged keeps the outputs of an older ``ee3002``;
:func:`forget` drops one notebook's cached execution so that the next build
runs it again (``./dev check NAME`` does, for its example).

Command line: ``python -m ee3002.booknav fingerprint [ROOT]`` prints the
fingerprint; ``python -m ee3002.booknav check [ROOT]`` prints the problems
of ``ROOT/_build/html`` and exits 1 if there are any;
``python -m ee3002.booknav forget NOTEBOOK [ROOT]`` forgets its execution.
"""

from __future__ import annotations

import hashlib
import html
import json
import re
import sys
from pathlib import Path

__all__ = ["toc_files", "page_title", "fingerprint", "problems", "forget"]

_ITEM = re.compile(r'<li class="toctree-l1[^"]*"><a class="[^"]*reference internal" '
                   r'href="([^"]*)">(.*?)</a>', re.S)
_TITLE = re.compile(r"<title>(.*?)(?: &#8212;.*)?</title>", re.S)
_NEXT = re.compile(r'<a class="right-next"\s+href="([^"]*)"')
_PREV = re.compile(r'<a class="left-prev"\s+href="([^"]*)"')


def toc_files(root):
    """Every page of the book, in reading order, as in ``_toc.yml``.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory.

    Returns
    -------
    list of str
        Paths without suffix, e.g. ``["book/intro", "book/how-to-use", ...]``.
    """
    import yaml

    toc = yaml.safe_load((Path(root) / "_toc.yml").read_text("utf-8"))
    files = [toc["root"]]
    for part in toc.get("parts", []):
        for chapter in part.get("chapters", []):
            files.append(chapter["file"])
            files += [section["file"] for section in chapter.get("sections", [])]
    return files


def page_title(root, page):
    """The first level-one heading of a page's source (``.md`` or ``.ipynb``).

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory.
    page : str
        A table-of-contents entry, e.g. ``"notebooks/01-cruise-control"``.

    Returns
    -------
    str or None
        The heading's text, or None if the page or the heading is missing.
    """
    base = Path(root) / page
    if base.with_suffix(".md").exists():
        text = base.with_suffix(".md").read_text("utf-8")
    elif base.with_suffix(".ipynb").exists():
        cells = json.loads(base.with_suffix(".ipynb").read_text("utf-8"))["cells"]
        text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    else:
        return None
    match = re.search(r"^# (.+)$", text, flags=re.M)
    return match.group(1).strip() if match else None


def fingerprint(root):
    """A digest of everything every page's navigation depends on.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory.

    Returns
    -------
    str
        SHA-256 (hex) of ``_toc.yml``, ``_config.yml`` and every page's title.
    """
    root = Path(root)
    digest = hashlib.sha256()
    for name in ("_toc.yml", "_config.yml"):
        digest.update((root / name).read_bytes())
    for page in toc_files(root):
        digest.update(f"\0{page}\0{page_title(root, page)}".encode())
    return digest.hexdigest()


def _relative(page, target):
    """Site path of link `target` found on `page` (both without ``.html``)."""
    if target == "#":
        return page
    parts = page.split("/")[:-1]
    for piece in target.split("#")[0].split("/"):
        if piece == "..":
            parts.pop()
        elif piece not in ("", "."):
            parts.append(piece)
    return "/".join(parts).removesuffix(".html")


def problems(root, site=None):
    """What the built pages' navigation gets wrong against the sources.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory.
    site : str or pathlib.Path, optional
        The built HTML; default ``root/_build/html``.

    Returns
    -------
    list of str
        One sentence per problem: a page missing, a sidebar that does not
        list every page in order with its current title, a "previous" or
        "next" link that does not follow the table of contents.  Empty when
        the build is right.
    """
    root = Path(root)
    site = Path(site) if site else root / "_build" / "html"
    pages = toc_files(root)
    found = []
    titles = {}
    for page in pages:
        path = site / f"{page}.html"
        if not path.exists():
            found.append(f"{page}.html is missing from {site}")
            continue
        text = path.read_text("utf-8")
        match = _TITLE.search(text)
        titles[page] = html.unescape(match.group(1)).strip() if match else None
    for k, page in enumerate(pages):
        path = site / f"{page}.html"
        if not path.exists():
            continue
        text = path.read_text("utf-8")
        items = [(_relative(page, href), html.unescape(re.sub(r"<[^>]+>", "", label)).strip())
                 for href, label in _ITEM.findall(text)]
        listed = [target for target, _ in items]
        # The root page is the site's landing page; the sidebar lists the rest.
        wanted = [p for p in pages if p in listed or p != pages[0]]
        if listed != wanted:
            found.append(f"{page}.html: the sidebar lists {listed}, the table of contents "
                         f"{wanted}")
        for target, label in items:
            if target in titles and titles[target] and label != titles[target]:
                found.append(f"{page}.html: the sidebar calls {target} {label!r}, its title is "
                             f"{titles[target]!r}")
        for pattern, other, word in ((_PREV, k - 1, "previous"), (_NEXT, k + 1, "next")):
            link = pattern.search(text)
            want = pages[other] if 0 <= other < len(pages) else None
            got = _relative(page, link.group(1)) if link else None
            if got != want:
                found.append(f"{page}.html: the {word} link goes to {got}, the table of "
                             f"contents says {want}")
    return found


def forget(root, notebook):
    """Make the next build execute `notebook` again.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory (the cache is ``_build/.jupyter_cache``).
    notebook : str or pathlib.Path
        The notebook, relative to `root` or absolute.

    Returns
    -------
    bool
        Whether a cached execution was dropped.  Either way the notebook's
        modification time is renewed, so that Sphinx reads it again.
    """
    root = Path(root)
    path = Path(notebook) if Path(notebook).is_absolute() else root / notebook
    dropped = False
    cache_dir = root / "_build" / ".jupyter_cache"
    if cache_dir.exists():
        import nbformat
        from jupyter_cache import get_cache

        cache = get_cache(str(cache_dir))
        try:
            record = cache.match_cache_notebook(nbformat.read(path, as_version=4))
        except KeyError:
            record = None
        if record is not None:
            cache.remove_cache(record.pk)
            dropped = True
    path.touch()
    return dropped


def main(argv=None):
    """``python -m ee3002.booknav fingerprint|check [ROOT]`` or ``forget NOTEBOOK [ROOT]``."""
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] not in ("fingerprint", "check", "forget"):
        print(__doc__.split("\n\n")[-1].strip(), file=sys.stderr)
        return 2
    if argv[0] == "forget":
        if len(argv) < 2:
            print("usage: python -m ee3002.booknav forget NOTEBOOK [ROOT]", file=sys.stderr)
            return 2
        dropped = forget(argv[2] if len(argv) > 2 else ".", argv[1])
        print(f"{argv[1]}: " + ("cached execution dropped" if dropped else "not cached"))
        return 0
    root = argv[1] if len(argv) > 1 else "."
    if argv[0] == "fingerprint":
        print(fingerprint(root))
        return 0
    found = problems(root)
    for line in found:
        print(line)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
