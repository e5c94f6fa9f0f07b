//! The batch evaluator: one program, or one template under many θ, over N histories at once.
//!
//! Histories are stored column-wise in a [`HistoryBatch`]: one column per (sensor, lag), plus the
//! suffix sums that `fold` needs, so `fold(+, (c - h))` costs `L*c - Σh` instead of L
//! subtractions and L additions. A [`CompiledExpr`] is a flat tape of vector operations over
//! those columns, run chunk by chunk so that its registers stay in the L1 cache. Work that
//! depends only on θ (like `L*c`) goes on a separate scalar tape, done once per call. After a
//! [`Workspace`] has grown to fit a tape, evaluation allocates nothing.

use crate::ast::{BinOp, CmpOp, Cond, Expr, Seq};
use crate::interp::{resolve_sensor, EvalError};
use pirl_core::History;

/// Histories per chunk: registers of this many values stay in the L1 cache.
const CHUNK: usize = 256;

/// N histories of the same shape, stored column-wise.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HistoryBatch {
    sensors: usize,
    window: usize,
    /// Column `sensor * window + lag`: the readings of `sensor` `lag` steps ago.
    values: Vec<Vec<f64>>,
    /// Column `sensor * window + lag`: the sum of the readings from `lag` to the oldest, added
    /// oldest first (the interpreter's order, so `fold(+, h)` agrees with it to the bit).
    sums: Vec<Vec<f64>>,
}

impl HistoryBatch {
    /// An empty batch for histories of `sensors` sensors over `window` steps.
    pub fn new(sensors: usize, window: usize) -> Self {
        let columns = sensors * window;
        Self {
            sensors,
            window,
            values: vec![Vec::new(); columns],
            sums: vec![Vec::new(); columns],
        }
    }

    /// The number of histories.
    pub fn len(&self) -> usize {
        self.values.first().map_or(0, Vec::len)
    }

    /// Whether the batch holds no history.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The number of sensors of each history.
    pub fn sensors(&self) -> usize {
        self.sensors
    }

    /// The window of each history.
    pub fn window(&self) -> usize {
        self.window
    }

    /// Forgets every history, keeping the memory.
    pub fn clear(&mut self) {
        self.values.iter_mut().chain(&mut self.sums).for_each(Vec::clear);
    }

    /// Appends a history.
    ///
    /// # Panics
    /// If the history's sensors or window differ from the batch's.
    pub fn push(&mut self, history: &History) {
        assert_eq!(
            (history.sensors(), history.window()),
            (self.sensors, self.window),
            "history shape differs from the batch's"
        );
        for sensor in 0..self.sensors {
            let mut sum = 0.0;
            for lag in (0..self.window).rev() {
                let value = history.get(sensor, lag);
                sum += value;
                let column = sensor * self.window + lag;
                self.values[column].push(value);
                self.sums[column].push(sum);
            }
        }
    }

    /// The batch of the given histories.
    pub fn from_histories<'a>(
        sensors: usize,
        window: usize,
        histories: impl IntoIterator<Item = &'a History>,
    ) -> Self {
        let mut batch = Self::new(sensors, window);
        for history in histories {
            batch.push(history);
        }
        batch
    }
}

/// Where an operand comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Src {
    /// A vector register.
    Reg(usize),
    /// A column of readings.
    Value(usize),
    /// A column of suffix sums.
    Sum(usize),
    /// A constant.
    Const(f64),
    /// A slot of the scalar tape, computed once per call.
    Scalar(usize),
}

impl Src {
    fn is_scalar(self) -> bool {
        matches!(self, Src::Const(_) | Src::Scalar(_))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Bin(BinOp),
    Cmp(CmpOp),
    And,
    Or,
    Neg,
    Not,
    Select,
}

/// One operation: `dst = kind(args)`. Unused arguments are `Const(0.0)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Op {
    kind: Kind,
    dst: usize,
    args: [Src; 3],
}

/// A scalar operation, or the loading of parameter θ_i into a slot.
#[derive(Clone, Copy, Debug, PartialEq)]
enum ScalarOp {
    Param { dst: usize, index: usize },
    Apply(Op),
}

/// A compiled expression, ready to evaluate over [`HistoryBatch`]es of one shape.
#[derive(Clone, Debug, PartialEq)]
pub struct CompiledExpr {
    scalar_ops: Vec<ScalarOp>,
    scalars: usize,
    ops: Vec<Op>,
    registers: usize,
    result: Src,
    params: usize,
    nodes: usize,
    sensors: usize,
    window: usize,
}

/// Scratch memory for evaluation, reused from call to call.
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    registers: Vec<Vec<f64>>,
    scalars: Vec<f64>,
}

/// A value operand as a kernel sees it.
#[derive(Clone, Copy)]
enum Operand<'a> {
    Vector(&'a [f64]),
    Scalar(f64),
}

impl CompiledExpr {
    /// Compiles `expr` for histories whose channels are named `sensor_names`, over `window`
    /// steps. Fails, naming the culprit, if the expression reads a sensor that is not there or
    /// reaches outside the window.
    pub fn new(expr: &Expr, sensor_names: &[String], window: usize) -> Result<Self, EvalError> {
        let mut compiler = Compiler {
            sensor_names,
            window,
            scalar_ops: Vec::new(),
            scalars: 0,
            ops: Vec::new(),
            free: Vec::new(),
            held: Vec::new(),
            registers: 0,
        };
        let result = compiler.expr(expr)?;
        Ok(Self {
            scalar_ops: compiler.scalar_ops,
            scalars: compiler.scalars,
            ops: compiler.ops,
            registers: compiler.registers,
            result,
            params: expr.param_count(),
            nodes: expr.size(),
            sensors: sensor_names.len(),
            window,
        })
    }

    /// The number of parameters θ the expression takes.
    pub fn params(&self) -> usize {
        self.params
    }

    /// The number of nodes of the source expression (for throughput figures).
    pub fn nodes(&self) -> usize {
        self.nodes
    }

    /// Evaluates the expression under `params` on every history of `batch`, writing one value
    /// per history into `out`.
    ///
    /// # Panics
    /// If `out.len() != batch.len()`, if the batch's shape is not the one compiled for, or if
    /// `params` is shorter than [`CompiledExpr::params`].
    pub fn eval(&self, batch: &HistoryBatch, params: &[f64], workspace: &mut Workspace, out: &mut [f64]) {
        assert_eq!(out.len(), batch.len(), "one output slot per history");
        assert_eq!(
            (batch.sensors, batch.window),
            (self.sensors, self.window),
            "batch shape differs from the compiled one"
        );
        assert!(
            params.len() >= self.params,
            "{} parameters given, {} needed",
            params.len(),
            self.params
        );
        workspace.fit(self);
        for op in &self.scalar_ops {
            match *op {
                ScalarOp::Param { dst, index } => workspace.scalars[dst] = params[index],
                ScalarOp::Apply(op) => {
                    let arg = |src| scalar_value(src, &workspace.scalars);
                    let value = apply_scalar(op.kind, arg(op.args[0]), arg(op.args[1]), arg(op.args[2]));
                    workspace.scalars[op.dst] = value;
                }
            }
        }
        let mut start = 0;
        while start < batch.len() {
            let end = (start + CHUNK).min(batch.len());
            for op in &self.ops {
                let mut dst = std::mem::take(&mut workspace.registers[op.dst]);
                let dst_chunk = &mut dst[..end - start];
                let operand = |src| operand(src, batch, workspace, start, end);
                run_vector(
                    op.kind,
                    dst_chunk,
                    operand(op.args[0]),
                    operand(op.args[1]),
                    operand(op.args[2]),
                );
                workspace.registers[op.dst] = dst;
            }
            match operand(self.result, batch, workspace, start, end) {
                Operand::Vector(v) => out[start..end].copy_from_slice(v),
                Operand::Scalar(s) => out[start..end].fill(s),
            }
            start = end;
        }
    }

    /// Evaluates a template under each θ of `thetas` in turn: `out` holds `batch.len()` values per
    /// θ, in θ order.
    pub fn eval_many<'t>(
        &self,
        batch: &HistoryBatch,
        thetas: impl IntoIterator<Item = &'t [f64]>,
        workspace: &mut Workspace,
        out: &mut [f64],
    ) {
        let n = batch.len();
        let mut chunks = out.chunks_exact_mut(n.max(1));
        for theta in thetas {
            let chunk = chunks.next().expect("`out` must hold batch.len() values per θ");
            self.eval(batch, theta, workspace, &mut chunk[..n]);
        }
    }
}

impl Workspace {
    /// An empty workspace; it grows to fit the first tape it runs.
    pub fn new() -> Self {
        Self::default()
    }

    fn fit(&mut self, tape: &CompiledExpr) {
        if self.registers.len() < tape.registers {
            self.registers.resize_with(tape.registers, Vec::new);
        }
        for register in &mut self.registers[..tape.registers] {
            if register.len() < CHUNK {
                register.resize(CHUNK, 0.0);
            }
        }
        if self.scalars.len() < tape.scalars {
            self.scalars.resize(tape.scalars, 0.0);
        }
    }
}

fn scalar_value(src: Src, scalars: &[f64]) -> f64 {
    match src {
        Src::Const(c) => c,
        Src::Scalar(i) => scalars[i],
        _ => unreachable!("scalar operations take scalar operands"),
    }
}

fn operand<'a>(
    src: Src,
    batch: &'a HistoryBatch,
    ws: &'a Workspace,
    start: usize,
    end: usize,
) -> Operand<'a> {
    match src {
        Src::Reg(r) => Operand::Vector(&ws.registers[r][..end - start]),
        Src::Value(c) => Operand::Vector(&batch.values[c][start..end]),
        Src::Sum(c) => Operand::Vector(&batch.sums[c][start..end]),
        Src::Const(c) => Operand::Scalar(c),
        Src::Scalar(i) => Operand::Scalar(ws.scalars[i]),
    }
}

fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

#[inline(always)]
fn apply_scalar(kind: Kind, a: f64, b: f64, c: f64) -> f64 {
    match kind {
        Kind::Bin(op) => op.apply(a, b),
        Kind::Cmp(op) => truth(op.apply(a, b)),
        Kind::And => truth(a != 0.0 && b != 0.0),
        Kind::Or => truth(a != 0.0 || b != 0.0),
        Kind::Neg => -a,
        Kind::Not => truth(a == 0.0),
        Kind::Select => {
            if a != 0.0 {
                b
            } else {
                c
            }
        }
    }
}

fn run_vector(kind: Kind, dst: &mut [f64], a: Operand, b: Operand, c: Operand) {
    match kind {
        Kind::Bin(BinOp::Add) => binary(dst, a, b, |x, y| x + y),
        Kind::Bin(BinOp::Sub) => binary(dst, a, b, |x, y| x - y),
        Kind::Bin(BinOp::Mul) => binary(dst, a, b, |x, y| x * y),
        Kind::Bin(BinOp::Div) => binary(dst, a, b, |x, y| x / y),
        Kind::Cmp(CmpOp::Lt) => binary(dst, a, b, |x, y| truth(x < y)),
        Kind::Cmp(CmpOp::Le) => binary(dst, a, b, |x, y| truth(x <= y)),
        Kind::Cmp(CmpOp::Gt) => binary(dst, a, b, |x, y| truth(x > y)),
        Kind::Cmp(CmpOp::Ge) => binary(dst, a, b, |x, y| truth(x >= y)),
        Kind::And => binary(dst, a, b, |x, y| truth(x != 0.0 && y != 0.0)),
        Kind::Or => binary(dst, a, b, |x, y| truth(x != 0.0 || y != 0.0)),
        Kind::Neg => binary(dst, a, b, |x, _| -x),
        Kind::Not => binary(dst, a, b, |x, _| truth(x == 0.0)),
        Kind::Select => select(dst, a, b, c),
    }
}

/// `dst[i] = f(a[i], b[i])`, with one loop per operand shape so that each vectorises.
#[inline(always)]
fn binary(dst: &mut [f64], a: Operand, b: Operand, f: impl Fn(f64, f64) -> f64) {
    match (a, b) {
        (Operand::Vector(a), Operand::Vector(b)) => {
            for ((d, x), y) in dst.iter_mut().zip(a).zip(b) {
                *d = f(*x, *y);
            }
        }
        (Operand::Vector(a), Operand::Scalar(y)) => {
            for (d, x) in dst.iter_mut().zip(a) {
                *d = f(*x, y);
            }
        }
        (Operand::Scalar(x), Operand::Vector(b)) => {
            for (d, y) in dst.iter_mut().zip(b) {
                *d = f(x, *y);
            }
        }
        (Operand::Scalar(x), Operand::Scalar(y)) => dst.fill(f(x, y)),
    }
}

fn select(dst: &mut [f64], cond: Operand, then: Operand, otherwise: Operand) {
    let at = |o: Operand, i: usize| match o {
        Operand::Vector(v) => v[i],
        Operand::Scalar(s) => s,
    };
    match (cond, then, otherwise) {
        (Operand::Vector(m), Operand::Vector(t), Operand::Vector(e)) => {
            for (((d, m), t), e) in dst.iter_mut().zip(m).zip(t).zip(e) {
                *d = if *m != 0.0 { *t } else { *e };
            }
        }
        _ => {
            for (i, d) in dst.iter_mut().enumerate() {
                *d = if at(cond, i) != 0.0 {
                    at(then, i)
                } else {
                    at(otherwise, i)
                };
            }
        }
    }
}

/// A sequence, compiled away: `tl`s pushed down to the sensor, maps kept for their lanes.
enum SeqCode {
    Sensor {
        channel: usize,
        skip: usize,
    },
    Map {
        op: BinOp,
        scalar: Src,
        seq: Box<SeqCode>,
        scalar_left: bool,
    },
}

impl SeqCode {
    fn skip(&self) -> usize {
        match self {
            SeqCode::Sensor { skip, .. } => *skip,
            SeqCode::Map { seq, .. } => seq.skip(),
        }
    }

    fn tail(self) -> Self {
        match self {
            SeqCode::Sensor { channel, skip } => SeqCode::Sensor {
                channel,
                skip: skip + 1,
            },
            SeqCode::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => SeqCode::Map {
                op,
                scalar,
                seq: Box::new(seq.tail()),
                scalar_left,
            },
        }
    }

    fn scalars(&self, out: &mut Vec<Src>) {
        if let SeqCode::Map { scalar, seq, .. } = self {
            out.push(*scalar);
            seq.scalars(out);
        }
    }
}

struct Compiler<'a> {
    sensor_names: &'a [String],
    window: usize,
    scalar_ops: Vec<ScalarOp>,
    scalars: usize,
    ops: Vec<Op>,
    free: Vec<usize>,
    /// Registers of map scalars, read by every lane and so released only with their sequence.
    held: Vec<usize>,
    registers: usize,
}

impl Compiler<'_> {
    fn release(&mut self, src: Src) {
        if let Src::Reg(r) = src {
            if !self.held.contains(&r) {
                self.free.push(r);
            }
        }
    }

    /// Emits `kind(args)`: folded if all are constants, on the scalar tape if all are scalars,
    /// on the vector tape otherwise. Operand registers are released.
    fn emit(&mut self, kind: Kind, args: [Src; 3]) -> Src {
        if let [Src::Const(a), Src::Const(b), Src::Const(c)] = args {
            return Src::Const(apply_scalar(kind, a, b, c));
        }
        if args.iter().all(|a| a.is_scalar()) {
            let dst = self.scalars;
            self.scalars += 1;
            self.scalar_ops.push(ScalarOp::Apply(Op { kind, dst, args }));
            return Src::Scalar(dst);
        }
        let dst = self.free.pop().unwrap_or_else(|| {
            self.registers += 1;
            self.registers - 1
        });
        args.iter().for_each(|&a| self.release(a));
        self.ops.push(Op { kind, dst, args });
        Src::Reg(dst)
    }

    fn emit2(&mut self, kind: Kind, a: Src, b: Src) -> Src {
        self.emit(kind, [a, b, Src::Const(0.0)])
    }

    fn expr(&mut self, expr: &Expr) -> Result<Src, EvalError> {
        Ok(match expr {
            Expr::Const(v) => Src::Const(*v),
            Expr::Action(k) => Src::Const(*k as f64),
            Expr::Param(index) => {
                let dst = self.scalars;
                self.scalars += 1;
                self.scalar_ops.push(ScalarOp::Param { dst, index: *index });
                Src::Scalar(dst)
            }
            Expr::Peek { seq, index } => {
                let code = self.seq(seq)?;
                let len = self.window - code.skip();
                let lane = if *index < 0 {
                    (-index - 1) as usize
                } else {
                    (len as i64 - 1 - index) as usize
                };
                if lane >= len {
                    return Err(EvalError::IndexOutOfRange { index: *index, len });
                }
                let value = self.lane(&code, lane);
                self.release_code(&code);
                value
            }
            Expr::Fold(seq) => {
                let code = self.seq(seq)?;
                let value = self.fold(&code);
                self.release_code(&code);
                value
            }
            Expr::Binary { op, lhs, rhs } => {
                let a = self.expr(lhs)?;
                let b = self.expr(rhs)?;
                self.emit2(Kind::Bin(*op), a, b)
            }
            Expr::Neg(inner) => {
                let a = self.expr(inner)?;
                self.emit2(Kind::Neg, a, Src::Const(0.0))
            }
            Expr::If {
                cond,
                then,
                otherwise,
            } => {
                let mask = self.cond(cond)?;
                let a = self.expr(then)?;
                let b = self.expr(otherwise)?;
                self.emit(Kind::Select, [mask, a, b])
            }
        })
    }

    fn cond(&mut self, cond: &Cond) -> Result<Src, EvalError> {
        Ok(match cond {
            Cond::Cmp { op, lhs, rhs } => {
                let a = self.expr(lhs)?;
                let b = self.expr(rhs)?;
                self.emit2(Kind::Cmp(*op), a, b)
            }
            Cond::And(a, b) => {
                let a = self.cond(a)?;
                let b = self.cond(b)?;
                self.emit2(Kind::And, a, b)
            }
            Cond::Or(a, b) => {
                let a = self.cond(a)?;
                let b = self.cond(b)?;
                self.emit2(Kind::Or, a, b)
            }
            Cond::Not(inner) => {
                let a = self.cond(inner)?;
                self.emit2(Kind::Not, a, Src::Const(0.0))
            }
        })
    }

    fn seq(&mut self, seq: &Seq) -> Result<SeqCode, EvalError> {
        let code = match seq {
            Seq::Sensor(sensor) => SeqCode::Sensor {
                channel: resolve_sensor(sensor, self.sensor_names, self.sensor_names.len())?,
                skip: 0,
            },
            Seq::Tail(inner) => self.seq(inner)?.tail(),
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let scalar = self.expr(scalar)?;
                if let Src::Reg(r) = scalar {
                    self.held.push(r);
                }
                SeqCode::Map {
                    op: *op,
                    scalar,
                    seq: Box::new(self.seq(seq)?),
                    scalar_left: *scalar_left,
                }
            }
        };
        if code.skip() >= self.window {
            return Err(EvalError::EmptySequence);
        }
        Ok(code)
    }

    /// Releases the registers a sequence's maps hold, once the sequence has been read.
    fn release_code(&mut self, code: &SeqCode) {
        let mut scalars = Vec::new();
        code.scalars(&mut scalars);
        for scalar in scalars {
            if let Src::Reg(r) = scalar {
                self.held.retain(|&h| h != r);
            }
            self.release(scalar);
        }
    }

    /// Lane `k` of a sequence (0 = most recent).
    fn lane(&mut self, code: &SeqCode, k: usize) -> Src {
        match code {
            SeqCode::Sensor { channel, skip } => Src::Value(channel * self.window + skip + k),
            SeqCode::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let element = self.lane(seq, k);
                self.apply_map(*op, *scalar, element, *scalar_left)
            }
        }
    }

    /// `scalar op x`, or `x op scalar`.
    fn apply_map(&mut self, op: BinOp, scalar: Src, x: Src, scalar_left: bool) -> Src {
        let (a, b) = if scalar_left { (scalar, x) } else { (x, scalar) };
        self.emit2(Kind::Bin(op), a, b)
    }

    /// The sum of a sequence's lanes, with the algebra that avoids touching each lane.
    fn fold(&mut self, code: &SeqCode) -> Src {
        match code {
            SeqCode::Sensor { channel, skip } => Src::Sum(channel * self.window + skip),
            SeqCode::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let len = (self.window - code.skip()) as f64;
                match (op, scalar_left) {
                    (BinOp::Add | BinOp::Sub, _) => {
                        let scaled = self.apply_map(BinOp::Mul, *scalar, Src::Const(len), false);
                        let inner = self.fold(seq);
                        match (op, scalar_left) {
                            (BinOp::Sub, true) => self.emit2(Kind::Bin(BinOp::Sub), scaled, inner),
                            (BinOp::Sub, false) => self.emit2(Kind::Bin(BinOp::Sub), inner, scaled),
                            _ => self.emit2(Kind::Bin(BinOp::Add), scaled, inner),
                        }
                    }
                    (BinOp::Mul, _) | (BinOp::Div, false) => {
                        let inner = self.fold(seq);
                        self.apply_map(*op, *scalar, inner, *scalar_left)
                    }
                    (BinOp::Div, true) => {
                        // Oldest first from 0.0, as the interpreter sums: starting from the
                        // oldest lane instead would keep a sum of -0.0s at -0.0, where the
                        // interpreter's 0.0 + -0.0 is 0.0 (and `c / fold(…)` an infinity of
                        // the other sign).
                        let lanes = self.window - code.skip();
                        let mut sum = Src::Const(0.0);
                        for k in (0..lanes).rev() {
                            let element = self.lane(code, k);
                            sum = self.emit2(Kind::Bin(BinOp::Add), sum, element);
                        }
                        sum
                    }
                }
            }
        }
    }
}
