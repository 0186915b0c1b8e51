//! The `replay` binary, the browser test's other half: what it prints for
//! a track is the host world's state after that track, and a bad track is
//! refused with its line named.

use std::io::Write;
use std::process::{Command, Output, Stdio};

use umirope_web::World;
use umirope_web::input::{LET_GO, RIGHT, THROW};
use umirope_web::level::LevelStorage;

fn run(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_replay"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the replay binary runs");
    child.stdin.take().expect("its stdin").write_all(stdin.as_bytes()).expect("the track written");
    child.wait_with_output().expect("it exits")
}

#[test]
fn replay_prints_the_worlds_state_after_the_track() {
    let track: Vec<u32> = [(20, 0), (1, LET_GO), (50, 0), (1, THROW), (40, RIGHT)]
        .iter()
        .flat_map(|&(n, bits)| std::iter::repeat_n(bits, n))
        .collect();
    let text: String = track.iter().map(|b| format!("{b}\n")).collect();
    let out = run(&["-"], &format!("# a comment\n{text}"));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    let mut storage = LevelStorage::new();
    let mut world = World::new(&mut storage);
    for &b in &track {
        world.step(b);
    }
    let t = world.tally();
    let want = format!(
        "frames={} hash={:016x} mode={} throws={} hooks={} pulled_back={} lets_go={} wraps={} unwraps={} restarts={}\n",
        track.len(),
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
    assert_eq!(String::from_utf8_lossy(&out.stdout), want);
}

#[test]
fn replay_trace_has_a_line_a_frame() {
    let out = run(&["--trace", "-"], "0\n2\n2\n");
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 5, "{stdout}"); // header, 3 frames, the summary
    assert_eq!(lines[0], "frame,mode,hand_x,hand_y,hook_x,hook_y,wraps,hash");
    assert!(lines[3].starts_with("3,HOOKED,"), "{}", lines[3]);
    assert!(lines[4].starts_with("frames=3 "), "{}", lines[4]);
}

#[test]
fn replay_refuses_a_bad_mask_naming_its_line() {
    let out = run(&["-"], "0\n0\n200\n");
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("track line 3") && stderr.contains("0..=127"), "{stderr}");
    assert!(out.stdout.is_empty());
}

#[test]
fn replay_wants_one_track() {
    let out = run(&[], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("usage: replay"));
}
