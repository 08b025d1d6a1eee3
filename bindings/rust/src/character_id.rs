//! Characters owned by their context, named by a `CharacterId`, so that a
//! context and its characters can be held (and moved) together.
use core::ptr::NonNull;

use crate::character::Character;
use crate::character_def::CharacterDef;
use crate::context::Context;
use crate::error::Result;
use crate::sys;

/// Names a character owned by a [`Context`] ([`Context::add_character`]).
/// Plain data (`Copy`, `Send`, `Sync`): keep it in a component. An id of a
/// removed character names nothing, even once its slot is reused; an id
/// only means something to the context that made it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CharacterId {
    index: u32,
    generation: u32,
}

/// One slot of the context's owned characters; `generation` counts its
/// removals, so that a stale id does not reach the slot's next character.
#[derive(Default)]
struct Slot {
    raw: Option<NonNull<sys::mfp_character>>,
    generation: u32,
}

/// The characters a context owns. The library destroys whichever are left
/// with the context (`mfp_context_destroy`), so this needs no `Drop`.
#[derive(Default)]
pub(crate) struct OwnedCharacters {
    slots: Vec<Slot>,
    free: Vec<u32>,
}

impl OwnedCharacters {
    fn get(&self, id: CharacterId) -> Option<NonNull<sys::mfp_character>> {
        let slot = self.slots.get(id.index as usize)?;
        if slot.generation == id.generation { slot.raw } else { None }
    }
}

impl<'r> Context<'r> {
    /// A new character owned by the context (destroyed by
    /// [`Context::remove_character`] or with the context), as
    /// [`Context::create_character`] makes one.
    pub fn add_character(&mut self, def: &CharacterDef) -> Result<CharacterId> {
        let raw = self.create_character(def)?.into_owned_by_context();
        let owned = &mut self.owned;
        let index = match owned.free.pop() {
            Some(index) => index,
            None => {
                owned.slots.push(Slot::default());
                u32::try_from(owned.slots.len() - 1).expect("fewer than 2^32 characters")
            }
        };
        let slot = &mut owned.slots[index as usize];
        slot.raw = Some(raw);
        Ok(CharacterId { index, generation: slot.generation })
    }

    /// A view of the owned character `id` (every [`Character`] call, steps
    /// included); `None` if `id` names no character of this context.
    /// Dropping the view leaves the character.
    pub fn character(&self, id: CharacterId) -> Option<Character<'_>> {
        self.owned.get(id).map(|raw| Character::view(raw, self))
    }

    /// Destroys the owned character `id`; false if `id` names none.
    pub fn remove_character(&mut self, id: CharacterId) -> bool {
        let Some(raw) = self.owned.get(id) else { return false };
        let slot = &mut self.owned.slots[id.index as usize];
        slot.raw = None;
        slot.generation = slot.generation.wrapping_add(1);
        self.owned.free.push(id.index);
        // SAFETY: a live character of this context, now referenced by
        // nothing (views borrow the context, and &mut self excludes them).
        unsafe { sys::mfp_character_destroy(raw.as_ptr()) };
        true
    }
}
