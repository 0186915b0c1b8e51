//! `replay`: runs an input track (`src/track.rs`'s text form) on the host
//! build of the page's game and prints the state it ends in, as the page
//! shows it:
//!
//! ```text
//! cargo run --release --bin replay -- TRACK
//! frames=600 hash=0123456789abcdef mode=HOOKED throws=1 hooks=1 pulled_back=0 lets_go=1 wraps=2 unwraps=1 restarts=0
//! ```
//!
//! `-` reads the track from standard input. `--trace` also prints a CSV
//! line a frame before it (`frame,mode,hand_x,hand_y,hook_x,hook_y,wraps,hash`,
//! positions in px). Exit status 2 on a bad argument or track.

use std::io::Read;
use std::process::ExitCode;

use umirope_web::World;
use umirope_web::level::LevelStorage;

fn main() -> ExitCode {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let trace = args.first().is_some_and(|a| a == "--trace");
    if trace {
        args.remove(0);
    }
    let [path] = args.as_slice() else {
        eprintln!("usage: replay [--trace] TRACK   (a file of input masks, one a line; - for standard input)");
        return ExitCode::from(2);
    };
    let text = if path == "-" {
        let mut s = String::new();
        std::io::stdin().read_to_string(&mut s).map(|_| s)
    } else {
        std::fs::read_to_string(path)
    };
    let text = match text {
        Ok(t) => t,
        Err(e) => {
            eprintln!("replay: {path}: {e}");
            return ExitCode::from(2);
        }
    };
    let mut storage = LevelStorage::new();
    let mut world = World::new(&mut storage);
    if trace {
        println!("frame,mode,hand_x,hand_y,hook_x,hook_y,wraps,hash");
    }
    let stepped = umirope_web::track::parse(&text, |bits| {
        world.step(bits);
        if trace {
            let r = world.game().rope().rope();
            let (a, b) = (r.a().pos, r.b().pos);
            println!(
                "{},{},{:.2},{:.2},{:.2},{:.2},{},{:016x}",
                world.frame(),
                world.game().mode().name(),
                a.x,
                a.y,
                b.x,
                b.y,
                world.game().rope().wraps().len(),
                world.hash()
            );
        }
    });
    if let Err(e) = stepped {
        eprintln!("replay: {path}: {e}");
        return ExitCode::from(2);
    }
    let t = world.tally();
    println!(
        "frames={} hash={:016x} mode={} throws={} hooks={} pulled_back={} lets_go={} wraps={} unwraps={} restarts={}",
        world.frame(),
        world.hash(),
        world.game().mode().name(),
        t.throws,
        t.hooks,
        t.pulled_back,
        t.lets_go,
        t.wraps,
        t.unwraps,
        t.restarts
    );
    ExitCode::SUCCESS
}
