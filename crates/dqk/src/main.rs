//! The `dqk` command-line tool. (Filled by the CLI issues.)

fn main() {
    println!("dqk: subcommands arrive with the chain and ur-analytic crates");
}
