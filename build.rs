//! Embeds the page (`static/`) in the binary. memory-serve lists the files here; in a
//! release build it also brotli-compresses them once, at compile time, so the served
//! Plotly is precompressed (`src/api/assets.rs` serves them). A debug build reads the
//! files from disk at each request instead, so an edited page needs no rebuild (a new
//! file does: the list of files is made here, at build time).
//! (`.cargo/config.toml` sets `MEMORY_SERVE_QUIET`: no cargo warning per file.)

fn main() {
    memory_serve::load_directory("static");
}
