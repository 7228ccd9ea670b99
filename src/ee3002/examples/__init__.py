"""One module per lecture example; each exposes ``build() -> Model``."""
