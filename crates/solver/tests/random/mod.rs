//! What the random-game tests share: a deterministic generator, so that a failing seed is a
//! complete description of its game.

use pursue_tga::Relation;

pub struct Dice(pub u64);

impl Dice {
    pub fn roll(&mut self, sides: u64) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 33) % sides.max(1)
    }

    pub fn coin(&mut self) -> bool {
        self.roll(2) == 0
    }
}

pub const RELATIONS: [Relation; 5] =
    [Relation::Lt, Relation::Le, Relation::Eq, Relation::Ge, Relation::Gt];
