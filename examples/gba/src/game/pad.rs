//! `pad`: the GBA's pad as the shared game's input mask
//! ([`umirope_example_game::input`]): the arrows, A throws, B lets go,
//! Select starts again. The pad is read once a frame, and the game finds
//! the presses itself (a key held across frames is one press), as agb's
//! `is_just_pressed` would.

use agb::input::{Button, ButtonController};
use umirope_example_game::input;

/// Each pad button and the mask bit it sets.
const KEYS: [(Button, u32); 7] = [
    (Button::Left, input::LEFT),
    (Button::Right, input::RIGHT),
    (Button::Up, input::UP),
    (Button::Down, input::DOWN),
    (Button::A, input::THROW),
    (Button::B, input::LET_GO),
    (Button::Select, input::RESTART),
];

/// The buttons held this frame as an input mask.
#[must_use]
pub fn mask(pad: &ButtonController) -> u32 {
    KEYS.iter().filter(|&&(button, _)| pad.is_pressed(button)).fold(0, |bits, &(_, bit)| bits | bit)
}
