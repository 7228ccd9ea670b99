"""Serve a built book as a static host does: gzip-compressed, cacheable.

    python benchmarks/serve.py [--port 8000] [--directory _build/html]

Python's ``http.server`` sends every file uncompressed; GitHub Pages,
Netlify or nginx compress text (HTML, CSS, JS, SVG, JSON) and let the
browser cache static assets.  Lighthouse and ``./dev book --gzip`` use this
server so that their figures match what a reader gets from a real host.
Compressed bodies are kept in memory (the book is a few MB).
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import gzip
import http.server
import os
import socketserver
import threading
from pathlib import Path

from common import serving

#: Types a static host compresses (fonts, PNG and WOFF2 are compressed already).
COMPRESSIBLE = (".html", ".css", ".js", ".json", ".svg", ".txt", ".map", ".xml", ".ipynb",
                ".md", ".ttf", ".otf", ".eot")


class CompressingHandler(http.server.SimpleHTTPRequestHandler):
    """``SimpleHTTPRequestHandler`` with gzip for text and a cache lifetime."""

    cache = {}
    lock = threading.Lock()

    def log_message(self, *args):
        pass

    def end_headers(self):
        # Static assets under _static carry a digest or version; pages revalidate.
        if "/_static/" in self.path:
            self.send_header("Cache-Control", "public, max-age=86400")
        else:
            self.send_header("Cache-Control", "no-cache")
        super().end_headers()

    def send_head(self):
        path = self.translate_path(self.path)
        if os.path.isdir(path) or not path.endswith(COMPRESSIBLE) \
                or "gzip" not in self.headers.get("Accept-Encoding", "") \
                or not os.path.isfile(path):
            return super().send_head()
        stat = os.stat(path)
        key = (path, stat.st_mtime_ns, stat.st_size)
        with self.lock:
            body = self.cache.get(key)
            if body is None:
                body = gzip.compress(Path(path).read_bytes(), compresslevel=6, mtime=0)
                self.cache[key] = body
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Vary", "Accept-Encoding")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Last-Modified", self.date_time_string(stat.st_mtime))
        self.end_headers()
        import io

        return io.BytesIO(body)


class _Server(socketserver.ThreadingTCPServer):
    daemon_threads = True
    allow_reuse_address = True


@contextlib.contextmanager
def serve_compressed(site, port=0):
    """Serve the directory `site` gzip-compressed on 127.0.0.1; yields the
    base URL."""
    handler = functools.partial(CompressingHandler, directory=str(site))
    with serving(_Server(("127.0.0.1", port), handler)) as url:
        yield url


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--port", type=int, default=8000)
    parser.add_argument("--directory", default=str(Path(__file__).resolve().parents[1]
                                                   / "_build" / "html"))
    args = parser.parse_args(argv)
    handler = functools.partial(CompressingHandler, directory=args.directory)
    with _Server(("127.0.0.1", args.port), handler) as server:
        print(f"serving {args.directory} gzip-compressed on http://127.0.0.1:{args.port}/",
              flush=True)
        try:
            server.serve_forever()
        except KeyboardInterrupt:
            pass


if __name__ == "__main__":
    main()
