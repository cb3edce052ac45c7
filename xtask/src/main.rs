//! Project automation: `cargo xtask report` (filled by the benches/report issue).

fn main() {
    eprintln!("usage: cargo xtask report [--quick] (not implemented yet)");
    std::process::exit(2);
}
