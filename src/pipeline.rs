//! The one step pipeline every world runs: decide-city → channel → vehicle → actuate → judge →
//! reward → learn → record (ARCHITECTURE.md draws it).
//!
//! The city and the vehicle act one after the other within a step (the vehicle acts on what
//! the city's message delivered), so the pipeline is not a gym-style `step(action)`: a
//! [`World`] answers the pipeline's questions in order — what the city sees
//! ([`World::observe`]), what a message carries and delivers ([`World::transmit`]), what the
//! vehicle knows ([`World::vehicle_state`]), and how a move is judged and carried out
//! ([`World::advance`]) — while [`run_episode`] owns decisions, rewards, learning and the
//! record. Totals of a run are folded from its [`StepRecord`]s by [`Totals::add`], the only
//! place that totals a run.

use crate::agent::city::CityStates;
use crate::agent::learning::Policy;
use crate::agent::standard::{CpmCity, EffectiveCity, PeriodicCity, ReceiverModel, VehicleModel};
use crate::domain::{CityAction, VehicleAction, VehicleState, Zone};
use crate::error::{Error, Result};
use crate::frame::{self, Detection, EgoState, ObjectClass, SemanticFrame, VehicleView};
use crate::message::MessageConfig;
use crate::metrics::severity::{self, Body};
use crate::record::{min_option, ObjectRow, Unavoidable};
use crate::rewards::Rewards;
// The step's record and the run's totals live below the pipeline (`record`), where `metrics`
// reads them; they are the pipeline's output, so they are named from here too.
pub use crate::record::{Extended, Judgement, StepRecord, Totals};

/// Everything the pipeline needs from a world's config, resolved once.
#[derive(Clone, Debug)]
pub struct Rules {
    /// Distance per step of idle, slow, fast (cells or metres).
    pub speeds: [f64; 3],
    /// Table 1's `near` threshold.
    pub near: f64,
    /// Table 1's `far` threshold.
    pub far: f64,
    /// D_min.
    pub d_min: f64,
    /// A standing EV is never judged to violate D_min.
    pub standing_is_safe: bool,
    /// The rewards of a step (vehicle and city).
    pub rewards: Rewards,
    /// The city may send while the EV is outside its range.
    pub may_send_outside_range: bool,
    /// Free-space reports are on.
    pub free_space: bool,
    /// Message sizes.
    pub message: MessageConfig,
    /// Seconds per step (the channel's clock: step `t` is at `t · step_seconds`).
    pub step_seconds: f64,
    /// The city's state space.
    pub city_states: CityStates,
    /// The EV's body where the world's frames give it none (grid: `road.ev_length`,
    /// `road.ev_width`; a point on the cell road).
    pub body: Body,
    /// A step whose body-to-person distance falls below this is a close pass (m).
    pub close_pass_distance: f64,
    /// An encounter whose time-to-collision falls below this is a conflict (s).
    pub conflict_ttc: f64,
    /// The vehicle's receiver (what the effective city models).
    pub receiver: crate::receiver::ReceiverConfig,
}

impl Rules {
    /// Does the city decide this step? Only when it sees a pedestrian ahead and may send, or
    /// (free-space reports on) whenever the EV is in range.
    #[inline]
    pub fn city_acts(&self, zone: Zone, nearest_seen: Option<f64>) -> bool {
        if self.free_space && zone == Zone::In {
            return true; // with nobody to report it may still report free space
        }
        nearest_seen.is_some() && (zone == Zone::In || self.may_send_outside_range)
    }

    /// Judges a move of `speed` metres from frames (step order item 4): against the known
    /// pedestrians (`known`: onboard ∪ received) and against every pedestrian (`truth`).
    #[inline]
    pub fn judge(
        &self,
        ev: &EgoState,
        known: &[&[Detection]],
        truth: &[Detection],
        speed: f64,
    ) -> Judgement {
        let min_observed = frame::min_judged(ev, known, speed);
        let min_true = frame::min_judged(ev, &[truth], speed);
        let judged = !(self.standing_is_safe && speed == 0.0);
        let below = |d: Option<f64>| matches!(d, Some(d) if d < self.d_min);
        let observed_violation = judged && below(min_observed);
        Judgement {
            min_observed,
            min_true,
            observed_violation,
            true_violation: judged && below(min_true),
            unavoidable: Some(
                observed_violation
                    && self.speeds.iter().all(|&v| {
                        !(self.standing_is_safe && v == 0.0)
                            && below(frame::min_judged(ev, known, v))
                    }),
            ),
            ..Judgement::default()
        }
    }

    /// The severity of a move of `speed` metres against every person in `truth`
    /// ([`crate::metrics::severity`]): the smallest body-to-person distance during the step,
    /// whether it is a close pass, and the smallest time-to-collision (s); the ids of the
    /// persons whose TTC is below the conflict threshold go into `conflicting` (cleared first).
    /// Like D_min, a standing EV (with `standing_is_safe`) is not judged: a person who walks up
    /// to it is yielded to.
    pub fn severity(
        &self,
        ev: &EgoState,
        truth: &[Detection],
        speed: f64,
        conflicting: &mut Vec<u64>,
    ) -> Judgement {
        let body = if ev.has_body() {
            Body {
                length: ev.length,
                width: ev.width,
            }
        } else {
            self.body
        };
        conflicting.clear();
        let (mut closest, mut ttc): (Option<f64>, Option<f64>) = (None, None);
        let judged = !(self.standing_is_safe && speed == 0.0);
        for o in truth
            .iter()
            .filter(|o| judged && o.class != ObjectClass::FreeSpace)
        {
            let r = (o.s - ev.s, o.d - ev.d);
            let u = (o.v_s - speed, o.v_d);
            closest = min_option(closest, Some(severity::closest_approach(&body, r, u)));
            let t = severity::time_to_collision(&body, r, u).map(|t| t * self.step_seconds);
            if t.is_some_and(|t| t < self.conflict_ttc) {
                conflicting.push(o.id);
            }
            ttc = min_option(ttc, t);
        }
        Judgement {
            min_body_distance: closest,
            close_pass: closest.is_some_and(|d| d < self.close_pass_distance),
            min_ttc: ttc,
            ..Judgement::default()
        }
    }

    /// The vehicle's Table 1 state over what it knows (frames).
    #[inline]
    pub fn vehicle_state(&self, onboard: &SemanticFrame, received: &[Detection]) -> VehicleState {
        frame::vehicle_state(
            &onboard.ev,
            &[&onboard.objects, received],
            self.near,
            self.far,
        )
    }

    /// Adds a free-space report up to `clear_until` to `message` when they are on and apply
    /// (see [`frame::add_free_space`]); returns the number added (0 or 1).
    #[inline]
    pub fn free_space(
        &self,
        seen: &SemanticFrame,
        action: CityAction,
        clear_until: f64,
        message: &mut Vec<Detection>,
    ) -> u32 {
        (self.free_space && frame::add_free_space(seen, action, clear_until, message)) as u32
    }
}

/// What the city sees at the start of a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sight {
    /// Where the EV is relative to the city's coverage.
    pub zone: Zone,
    /// Distance to the nearest pedestrian the city sees ahead of the EV.
    pub nearest: Option<f64>,
    /// The world's clock (s): what a standard city decides on.
    pub now: f64,
}

/// What a city decided: an action over the world's own picture (table cities), or the objects
/// of a standard city's message.
#[derive(Clone, Debug, PartialEq)]
pub enum CityChoice {
    /// Send nothing, the nearest or all pedestrians ahead (built by the world).
    Table(CityAction),
    /// Exactly these objects (`cpm`, `periodic`).
    Objects(Vec<Detection>),
    /// Full transmission: every object the city's sensors see this step, ahead of the EV or
    /// not, in range or not (the paper's baseline of Figs. 5 and 11).
    Full,
}

impl CityChoice {
    /// The action the trace records (`all` for a standard city that sent, else `none`).
    pub fn action(&self) -> CityAction {
        match self {
            CityChoice::Table(a) => *a,
            CityChoice::Objects(o) if o.is_empty() => CityAction::None,
            CityChoice::Objects(_) | CityChoice::Full => CityAction::All,
        }
    }
}

/// What the city's message carried this step and what the channel delivered.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Transmission {
    /// Pedestrians the city sent.
    pub tx: u32,
    /// Free-space reports the city sent (None where the world has none).
    pub free: Option<u32>,
    /// Objects full transmission would have sent: every object the city's sensors see.
    pub full: u32,
    /// Objects delivered to the EV this step (None: no channel).
    pub rx: Option<u32>,
    /// Objects found lost this step (None: no channel).
    pub lost: Option<u32>,
}

/// How a step ends a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ending {
    /// The run goes on.
    Continue,
    /// The EV reached its destination (terminal: learned as such).
    Arrived,
    /// The step cap was reached (not an end of the task: not learned).
    Truncated,
    /// The simulation ended first (SUMO's end time): neither arrived nor truncated.
    Stopped,
}

impl Ending {
    /// The ending of a world's move: arrived first, then the step cap.
    #[inline]
    pub fn of(arrived: bool, truncated: bool) -> Ending {
        if arrived {
            Ending::Arrived
        } else if truncated {
            Ending::Truncated
        } else {
            Ending::Continue
        }
    }
}

/// What a move did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Advance {
    /// Trace time of the step (s).
    pub time: f64,
    /// The EV's position when it decided (cells or metres along its path).
    pub position: f64,
    /// Distance moved this step.
    pub moved: f64,
    /// How the move was judged.
    pub judgement: Judgement,
    /// Pedestrians the city's sensors see (None on the cell road).
    pub pedestrians_in_range: Option<u32>,
    /// Whether the run ends here.
    pub ending: Ending,
}

/// A world the pipeline drives: the cell road, the semantic grid or SUMO. A world owns its
/// state and never sees a policy.
pub trait World {
    /// Observes the step (step order item 1); None: the EV has left the world (SUMO).
    fn observe(&mut self) -> Result<Option<Sight>>;
    /// What the city's sensors see this step (the objects a standard city decides on).
    fn seen(&self) -> &[Detection];
    /// The ego state [`World::seen`]'s positions are relative to (default: none).
    fn seen_ev(&self) -> EgoState {
        EgoState::default()
    }
    /// Builds the city's message for `choice`, counts it and passes it through the channel;
    /// the world keeps what was delivered (item 2).
    fn transmit(&mut self, choice: &CityChoice, rules: &Rules) -> Result<Transmission>;
    /// The vehicle's Table 1 state over its onboard view and what was delivered (item 3).
    fn vehicle_state(&mut self, rules: &Rules) -> VehicleState;
    /// Judges the move of `action` and carries it out (items 4–6).
    fn advance(&mut self, action: VehicleAction, rules: &Rules) -> Result<Advance>;
    /// What the vehicle knows (after [`World::transmit`]): for a policy that
    /// [`Policy::sees`] (default: nothing known).
    fn vehicle_view(&self) -> VehicleView<'_> {
        VehicleView::default()
    }
    /// Reports in the City → EV channel not yet delivered (default: none).
    fn load(&self) -> u32 {
        0
    }
    /// The objects of this step's message (after [`World::transmit`]; default: none, a
    /// world without detections): what the city's model of the receiver is fed.
    fn sent(&self) -> &[Detection] {
        &[]
    }
    /// The objects log's scene as JSON (`objects_<stem>.json`; None: a world without frames).
    fn scene_json(&self) -> Option<String> {
        None
    }
    /// Appends the step's rows of the objects log ([`crate::objects`]); call it after the
    /// step's move (the frames still hold the step). A world without frames logs nothing.
    fn log_objects(&self, _record: &StepRecord, _out: &mut Vec<ObjectRow>) {}
}

/// What a city decides a step on.
#[derive(Clone, Copy, Debug)]
pub struct CityInput<'a> {
    /// The city's table state.
    pub state: usize,
    /// Whether a table city decides at all this step ([`Rules::city_acts`]).
    pub acts: bool,
    /// The world's clock (s).
    pub now: f64,
    /// What the city's sensors see.
    pub seen: &'a [Detection],
    /// The vehicle `seen` is drawn for (its frame's ego state; default where no one vehicle's).
    pub ev: EgoState,
    /// Reports in its channel not yet delivered, before this step's message ([`World::load`]).
    pub load: u32,
}

/// A city: the learned table, the paper's baselines (tables), or a standard city.
pub trait CityPolicy {
    /// Decides the step; a table whose action is no [`CityAction`] is an error.
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice>;
    /// Learns from a step (tabular learners only).
    fn learn(&mut self, _state: usize, _action: CityAction, _r: f64, _next: Option<usize>) {}
    /// Called at the end of each run.
    fn end_run(&mut self) {}
    /// A step's record once it is judged for good, before its reward is learned.
    fn record(&mut self, _record: &StepRecord) {}
    /// Whether it wants [`CityPolicy::draw`] (default: no; Python's rendered city).
    fn draws(&self) -> bool {
        false
    }
    /// A step's objects log rows, with the scene (JSON) at the run's first step.
    fn draw(&mut self, _rows: &[ObjectRow], _scene: Option<&str>) {}
}

impl<P: Policy> CityPolicy for P {
    #[inline(always)]
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice> {
        Ok(CityChoice::Table(match input.acts {
            true => city_action(self, input.state)?,
            false => CityAction::None,
        }))
    }

    #[inline(always)]
    fn learn(&mut self, state: usize, action: CityAction, r: f64, next: Option<usize>) {
        Policy::learn(self, state, action.index(), r, next);
    }

    fn end_run(&mut self) {
        Policy::end_run(self);
    }

    fn record(&mut self, record: &StepRecord) {
        Policy::record(self, record);
    }

    fn draws(&self) -> bool {
        Policy::draws(self)
    }

    fn draw(&mut self, rows: &[ObjectRow], scene: Option<&str>) {
        Policy::draw(self, rows, scene);
    }
}

/// The `full` baseline's city: all sensor data, every step ([`CityChoice::Full`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct FullCity;

impl CityPolicy for FullCity {
    fn decide(&mut self, _input: &CityInput) -> Result<CityChoice> {
        Ok(CityChoice::Full)
    }
}

impl CityPolicy for CpmCity {
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice> {
        Ok(CityChoice::Objects(CpmCity::decide(
            self, input.now, input.seen,
        )))
    }
}

impl CityPolicy for EffectiveCity {
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice> {
        Ok(CityChoice::Objects(EffectiveCity::decide(
            self, input.now, &input.ev, input.seen,
        )))
    }

    fn end_run(&mut self) {
        self.reset();
    }
}

impl CityPolicy for PeriodicCity {
    fn decide(&mut self, input: &CityInput) -> Result<CityChoice> {
        Ok(CityChoice::Objects(PeriodicCity::decide(
            self, input.now, input.seen,
        )))
    }
}

/// A transition (state, action, reward) waiting for its successor state before it is learned.
type Pending<S, A> = Option<(S, A, f64)>;
/// The city's: its table state and action.
type CityPending = Pending<usize, CityAction>;
/// The vehicle's: its Table 1 state and action.
type VehiclePending = Pending<VehicleState, VehicleAction>;

/// The city's part of a step.
struct CityStep {
    state: usize,
    acts: bool,
    action: CityAction,
    sent: Transmission,
}

/// The city's model of the vehicle's receiver, for the extended (`stale`) city state: made
/// at a run's first step from `rules` (looking as far ahead as the states say), None with the
/// paper's state.
fn receiver_model<'a>(
    model: &'a mut Option<ReceiverModel>,
    rules: &Rules,
) -> Option<&'a mut ReceiverModel> {
    let ahead_s = rules.city_states.staleness()?;
    let vehicle = VehicleModel {
        near: rules.near,
        far: rules.far,
        receiver: rules.receiver.clone(),
        velocity_step_s: rules.step_seconds,
    };
    Some(model.get_or_insert_with(|| ReceiverModel::new(&vehicle, ahead_s)))
}

/// Step order item 2: the city learns its previous transition, decides and sends (and, with
/// the stale state, its model of the receiver gets what was sent).
#[inline(always)]
fn city_step<W, C>(
    world: &mut W,
    rules: &Rules,
    city: &mut C,
    sight: &Sight,
    (pending, model): (&mut CityPending, &mut Option<ReceiverModel>),
) -> Result<CityStep>
where
    W: World,
    C: CityPolicy + ?Sized,
{
    let mut state = rules.city_states.index(sight.zone, sight.nearest);
    let model = receiver_model(model, rules);
    if let Some(m) = model.as_deref() {
        let stale = m.stale((sight.now, &world.seen_ev()), world.seen());
        state = rules.city_states.with_stale(state, stale);
    }
    if let Some((s, a, r)) = pending.take() {
        city.learn(s, a, r, Some(state));
    }
    let acts = rules.city_acts(sight.zone, sight.nearest);
    let choice = city.decide(&CityInput {
        state,
        acts,
        now: sight.now,
        seen: world.seen(),
        ev: world.seen_ev(),
        load: world.load(),
    })?;
    let sent = world.transmit(&choice, rules)?;
    if let Some(m) = model {
        m.receive((sight.now, &world.seen_ev()), world.sent());
    }
    Ok(CityStep {
        state,
        acts,
        action: choice.action(),
        sent,
    })
}

/// Step order item 2: a table city's action in its table state `state`; an index that is no
/// [`CityAction`] is an error (a table or learner of another shape), never a silent none.
#[inline(always)]
fn city_action<P: Policy + ?Sized>(city: &mut P, state: usize) -> Result<CityAction> {
    let a = city.act(state);
    CityAction::from_index(a).ok_or_else(|| {
        Error::input(
            "city policy",
            format!(
                "chose action {a} in state {state}: not an action ({})",
                CityAction::names().join(", ")
            ),
        )
    })
}

/// Step order item 3: the vehicle policy's action in `state`; an index that is no
/// [`VehicleAction`] is an error (a table or learner of another shape), never a silent idle.
#[inline(always)]
fn vehicle_action<V: Policy + ?Sized>(
    vehicle: &mut V,
    state: VehicleState,
) -> Result<VehicleAction> {
    let a = vehicle.act(state.index());
    VehicleAction::from_index(a).ok_or_else(|| {
        Error::input(
            "vehicle policy",
            format!(
                "chose action {a} in state {state}: not an action ({})",
                VehicleAction::names().join(", ")
            ),
        )
    })
}

/// Learns the last transitions of a run that arrived (terminal: no successor).
fn learn_terminal<C, V>(
    city: &mut C,
    vehicle: &mut V,
    done: (VehicleState, VehicleAction, f64),
    city_done: CityPending,
) where
    C: CityPolicy + ?Sized,
    V: Policy + ?Sized,
{
    vehicle.learn(done.0.index(), done.1.index(), done.2, None);
    if let Some((s, a, r)) = city_done {
        city.learn(s, a, r, None);
    }
}

/// One run's state between its steps: the totals so far, the transitions waiting for their
/// successor states and the step just taken. [`run_episode`] drives one vehicle through it; a
/// world with several vehicles in one simulation (SUMO fleets) keeps one per vehicle and
/// calls [`Episode::step`] and [`Episode::conclude`] for each, so every vehicle's step has the
/// one order of this module.
#[derive(Debug, Default)]
pub struct Episode {
    totals: Totals,
    pending_city: CityPending,
    pending_vehicle: VehiclePending,
    step: u32,
    /// The last step's transitions, learned by [`Episode::conclude`].
    last: Option<((VehicleState, VehicleAction, f64), CityPending)>,
    /// The last step's record, given to the policies by [`Episode::conclude`].
    last_record: Option<StepRecord>,
    /// The step's objects log rows, for policies that draw.
    rows: Vec<ObjectRow>,
    /// The city's model of the vehicle's receiver (the stale city state only).
    model: Option<ReceiverModel>,
}

impl Episode {
    /// Items 2–7 of a step whose observation (item 1) was `sight`: the city decides and sends,
    /// the vehicle acts, the world judges and moves, rewards are given and the step recorded
    /// (and added to the totals). Returns the record and how the world says the move ended.
    pub fn step<W, C, V>(
        &mut self,
        world: &mut W,
        rules: &Rules,
        city: &mut C,
        vehicle: &mut V,
        sight: &Sight,
    ) -> Result<(StepRecord, Ending)>
    where
        W: World,
        C: CityPolicy + ?Sized,
        V: Policy + ?Sized,
    {
        // 2. the city decides and sends
        let CityStep {
            state: city_state,
            acts,
            action: city_action,
            sent,
        } = city_step(
            world,
            rules,
            city,
            sight,
            (&mut self.pending_city, &mut self.model),
        )?;
        // 3. the vehicle acts on what it knows
        let state = world.vehicle_state(rules);
        if vehicle.sees() {
            vehicle.see(&world.vehicle_view());
        }
        if let Some((s, a, r)) = self.pending_vehicle.take() {
            vehicle.learn(s.index(), a.index(), r, Some(state.index()));
        }
        let action = vehicle_action(vehicle, state)?;
        // 4–6. judge, move
        let moved = world.advance(action, rules)?;
        // 7. rewards, record
        let reports = sent.tx + sent.free.unwrap_or(0); // a free-space report is a report too
        let (r_vehicle, r_city) =
            (rules.rewards).of_step(action, moved.judgement.true_violation, reports);
        let record = StepRecord {
            step: self.step,
            time: moved.time,
            position: moved.position,
            speed: moved.moved,
            state,
            action,
            city_state,
            city_action,
            in_city_range: sight.zone == Zone::In,
            tx_objects: sent.tx,
            full_objects: sent.full,
            tx_bytes: rules.message.bytes_with(sent.tx, sent.free.unwrap_or(0)),
            full_bytes: rules.message.bytes(sent.full),
            free_space: sent.free,
            rx_objects: sent.rx,
            lost_objects: sent.lost,
            pedestrians_in_range: moved.pedestrians_in_range,
            judgement: moved.judgement,
            reward_vehicle: r_vehicle,
            reward_city: r_city,
            lane: None,
        };
        self.totals.add(&record);
        self.draw(world, (&mut *city, &mut *vehicle), &record);
        self.step += 1;
        let done = (state, action, r_vehicle);
        let city_done = acts.then_some((city_state, city_action, r_city));
        self.last = Some((done, city_done));
        self.last_record = Some(record);
        Ok((record, moved.ending))
    }

    /// Learns the city's pending transition (the last step's, if the city acted in it) with
    /// `state` as its successor on `city`, now rather than in the next [`Episode::step`]: a
    /// city that decides for this vehicle elsewhere (a fleet's broadcast) learns before it
    /// decides, as a city of its own does.
    pub fn learn_city<C: CityPolicy + ?Sized>(&mut self, city: &mut C, state: usize) {
        if let Some((s, a, r)) = self.pending_city.take() {
            city.learn(s, a, r, Some(state));
        }
    }

    /// Gives the step's objects log rows (and at the first step the scene) to the policies that
    /// draw ([`Policy::draws`]; none of the core's do).
    fn draw<W, C, V>(&mut self, world: &W, (city, vehicle): (&mut C, &mut V), record: &StepRecord)
    where
        W: World,
        C: CityPolicy + ?Sized,
        V: Policy + ?Sized,
    {
        let (c, v) = (city.draws(), vehicle.draws());
        if !(c || v) {
            return;
        }
        self.rows.clear();
        world.log_objects(record, &mut self.rows);
        let scene = (self.step == 0).then(|| world.scene_json()).flatten();
        if v {
            vehicle.draw(&self.rows, scene.as_deref());
        }
        if c {
            city.draw(&self.rows, scene.as_deref());
        }
    }

    /// Sets the true violation of the last step, `record` (as [`Episode::step`] returned it),
    /// to `violation`, for a world that learns the truth of a step only after its move (SUMO
    /// judges a standing EV by its own collision report); the record, the totals and the
    /// rewards still to be learned follow. Call it before [`Episode::conclude`].
    pub fn rejudge_last(&mut self, record: &mut StepRecord, rules: &Rules, violation: bool) {
        if record.judgement.true_violation == violation {
            return;
        }
        let Some((done, city_done)) = self.last.as_mut() else {
            return;
        };
        let reports = record.tx_objects + record.free_space.unwrap_or(0);
        let (r_vehicle, r_city) = rules.rewards.of_step(record.action, violation, reports);
        let t = &mut self.totals;
        t.return_vehicle += r_vehicle - record.reward_vehicle;
        t.return_city += r_city - record.reward_city;
        let sign = |n: &mut u32| {
            *n = if violation {
                *n + 1
            } else {
                n.saturating_sub(1)
            }
        };
        sign(&mut t.true_violations);
        if let (Some(e), true) = (t.extended.as_mut(), record.in_city_range) {
            sign(&mut e.true_violations_in_range);
        }
        // A classifying judge: a standing EV's violation is a person walking into it.
        if let Some(u) = record.judgement.true_unavoidable.as_mut() {
            let was = *u != Unavoidable::No && record.judgement.true_violation;
            *u = if violation {
                Unavoidable::StandingHit
            } else {
                Unavoidable::No
            };
            if let Some(e) = t.extended.as_mut() {
                let n = (violation as u32, was as u32);
                e.true_unavoidable = e.true_unavoidable + n.0 - n.1;
                if record.in_city_range {
                    e.true_unavoidable_in_range = e.true_unavoidable_in_range + n.0 - n.1;
                }
            }
        }
        done.2 = r_vehicle;
        if let Some(c) = city_done.as_mut() {
            c.2 = r_city;
        }
        record.judgement.true_violation = violation;
        (record.reward_vehicle, record.reward_city) = (r_vehicle, r_city);
        self.last_record = Some(*record);
    }

    /// Item 8: learns the last step's transitions as `ending` says (terminal on arrival, none
    /// on truncation or a stop); true when the run ends there.
    pub fn conclude<C, V>(&mut self, city: &mut C, vehicle: &mut V, ending: Ending) -> bool
    where
        C: CityPolicy + ?Sized,
        V: Policy + ?Sized,
    {
        let Some((done, city_done)) = self.last.take() else {
            return false;
        };
        if let Some(r) = self.last_record.take() {
            vehicle.record(&r);
            city.record(&r);
        }
        match ending {
            Ending::Continue => {
                (self.pending_vehicle, self.pending_city) = (Some(done), city_done);
                false
            }
            Ending::Arrived => {
                learn_terminal(city, vehicle, done, city_done);
                self.totals.arrived = true;
                true
            }
            // Not an end of the task: the last transition has no successor and is not learned.
            Ending::Truncated => {
                self.totals.truncated = true;
                true
            }
            Ending::Stopped => true,
        }
    }

    /// Ends the run (the policies' `end_run`) and returns its totals.
    pub fn finish<C, V>(self, city: &mut C, vehicle: &mut V) -> Totals
    where
        C: CityPolicy + ?Sized,
        V: Policy + ?Sized,
    {
        city.end_run();
        vehicle.end_run();
        self.totals
    }
}

/// Runs one episode from the world's current (reset) state; `on_step` sees every step.
pub fn run_episode<W, C, V>(
    world: &mut W,
    rules: &Rules,
    city: &mut C,
    vehicle: &mut V,
    mut on_step: impl FnMut(&StepRecord, &W),
) -> Result<Totals>
where
    W: World,
    C: CityPolicy + ?Sized,
    V: Policy + ?Sized,
{
    let mut episode = Episode::default();
    while let Some(sight) = world.observe()? {
        let (record, ending) = episode.step(world, rules, city, vehicle, &sight)?;
        on_step(&record, world);
        if episode.conclude(city, vehicle, ending) {
            break;
        }
    }
    Ok(episode.finish(city, vehicle))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::agent::learning::TablePolicy;
    use crate::domain::Density;
    use crate::protocol::{Learnable, Resettable, RunSeeds};
    use crate::road::config::LineConfig;

    /// A run on the cell road with `vehicle` as the vehicle and a silent city.
    fn run(vehicle: &mut TablePolicy) -> Result<Totals> {
        let silent =
            vec![CityAction::None.index(); LineConfig::default().rules().city_states.len()];
        run_with(&mut TablePolicy(silent), vehicle)
    }

    /// A run on the cell road with `city` and `vehicle`.
    fn run_with(city: &mut TablePolicy, vehicle: &mut TablePolicy) -> Result<Totals> {
        let cfg = LineConfig::default();
        let rules = cfg.rules();
        let mut world = cfg.world(false);
        let density = Density {
            p_enter: 0.05,
            p_exit: Some(0.5),
        };
        world.reset(
            density,
            RunSeeds {
                world: 1,
                channel: 2,
            },
        )?;
        run_episode(&mut world, &rules, city, vehicle, |_, _| {})
    }

    #[test]
    fn an_action_that_is_none_is_an_error_not_idle() {
        let fast = VehicleAction::Fast.index();
        assert!(run(&mut TablePolicy(vec![fast; VehicleState::COUNT])).is_ok());
        let mut bad = TablePolicy(vec![VehicleAction::COUNT; VehicleState::COUNT]);
        let e = run(&mut bad).unwrap_err().to_string();
        assert!(
            e.starts_with("vehicle policy: chose action 3 in state ")
                && e.contains("idle, slow, fast"),
            "{e}"
        );
    }

    #[test]
    fn a_city_action_that_is_none_is_an_error_not_silence() {
        let fast = || TablePolicy(vec![VehicleAction::Fast.index(); VehicleState::COUNT]);
        let states = LineConfig::default().rules().city_states.len();
        let all = CityAction::All.index();
        assert!(run_with(&mut TablePolicy(vec![all; states]), &mut fast()).is_ok());
        let mut bad = TablePolicy(vec![CityAction::COUNT; states]);
        let e = run_with(&mut bad, &mut fast()).unwrap_err().to_string();
        assert!(
            e.starts_with("city policy: chose action 3 in state ")
                && e.contains("none, nearest, all"),
            "{e}"
        );
    }
}
