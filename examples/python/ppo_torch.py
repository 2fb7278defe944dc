#!/usr/bin/env python3
"""A short PPO in PyTorch on tandem's bound VecEnv: another RL stack training on tandem's environment.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/ppo_torch.py --minutes 4

Trains on the flat mini-curriculum configs/python_ppo.yaml (no boxes, 2-4 m paths, 15 s episodes) and prints,
every few iterations, the success rate of the episodes that ended and the mean curriculum level; before and
after training it measures the deterministic policy's success on one fresh episode per env (docs/python.md).
The network, the clipped Gaussian around a scaled-tanh mean, the running observation normaliser, GAE with the
time-out bootstrap and the KL-adaptive learning rate follow tandem's C++ learner (rl/ppo.h), in ~200 lines.
"""
import argparse
import time

import numpy as np

import tandem  # before torch: tandem sets OMP_WAIT_POLICY=PASSIVE before libgomp loads
import torch
import torch.nn as nn


class RunningNorm:
    """Running mean and variance of the observations (Chan's parallel update), applied with a clip at 5."""

    def __init__(self, dim):
        self.mean, self.var, self.count = torch.zeros(dim), torch.ones(dim), 1e-4

    def update(self, x):
        m, v, n = x.mean(0), x.var(0, unbiased=False), x.shape[0]
        delta, total = m - self.mean, self.count + n
        self.mean = self.mean + delta * n / total
        self.var = (self.var * self.count + v * n + delta ** 2 * self.count * n / total) / total
        self.count = total

    def __call__(self, x):
        return ((x - self.mean) / torch.sqrt(self.var + 1e-8)).clamp(-5.0, 5.0)


def mlp(sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            layers.append(nn.ELU())
    return nn.Sequential(*layers)


class ActorCritic(nn.Module):
    def __init__(self, obs_dim, act_dim, low, high, hidden, init_std):
        super().__init__()
        self.actor = mlp([obs_dim, *hidden, act_dim])
        self.critic = mlp([obs_dim, *hidden, 1])
        self.log_std = nn.Parameter(torch.full((act_dim,), float(np.log(init_std))))
        self.low, self.high = float(low), float(high)

    def mean(self, x):  # the scaled tanh of tandem's actor head
        return self.low + (torch.tanh(self.actor(x)) + 1.0) * 0.5 * (self.high - self.low)

    def dist(self, x):
        return torch.distributions.Normal(self.mean(x), self.log_std.clamp(-5.0, 0.0).exp())


def success_of_fresh_episodes(model, norm, args):
    """Deterministic policy, one fresh episode per env (seed 1000 + i), levels 0..2 as the curriculum starts."""
    env = tandem.VecEnv(config=args.config, num_envs=args.num_envs, seed=1000, threads=args.threads)
    obs = torch.as_tensor(np.array(env.reset()))
    first = np.full(env.num_envs, -1)
    with torch.no_grad():
        while (first < 0).any():
            a = model.mean(norm(obs)).numpy()
            o, _, terminated, truncated, infos = env.step(a)
            for e in infos["episodes"]:
                if first[e["env_id"]] < 0:
                    first[e["env_id"]] = int(e["success"])
            obs = torch.as_tensor(np.array(o))
    return first.mean()


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--config", default="configs/python_ppo.yaml")
    p.add_argument("--num-envs", type=int, default=64)
    p.add_argument("--steps", type=int, default=24, help="transitions per env per iteration")
    p.add_argument("--minutes", type=float, default=4.0, help="training wall-clock budget")
    p.add_argument("--iterations", type=int, default=100000, help="stop earlier after this many")
    p.add_argument("--threads", type=int, default=2, help="env worker threads (torch uses as many)")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)

    env = tandem.VecEnv(config=args.config, num_envs=args.num_envs, seed=args.seed, threads=args.threads)
    n, d, T = env.num_envs, env.obs_dim, args.steps
    model = ActorCritic(d, env.action_dim, env.action_low, env.action_high, (128, 128, 128), 0.5)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    norm = RunningNorm(d)
    gamma, lam, clip, epochs, minibatches, desired_kl = 0.99, 0.95, 0.2, 5, 4, 0.01
    print(f"{env}: {len(env.reward_term_names)} reward terms, {env.num_levels} levels")
    before = success_of_fresh_episodes(model, norm, args)
    print(f"before training: success {100 * before:.1f}% of {n} fresh episodes (deterministic policy)")

    obs = torch.as_tensor(np.array(env.reset()))
    buf_obs, buf_act = torch.zeros(T, n, d), torch.zeros(T, n, env.action_dim)
    buf_logp, buf_val, buf_rew, buf_done = (torch.zeros(T, n) for _ in range(4))
    t0, it, env_time, window = time.time(), 0, 0.0, []
    while it < args.iterations and time.time() - t0 < 60.0 * args.minutes:
        it += 1
        with torch.no_grad():
            for t in range(T):
                norm.update(obs)
                x = norm(obs)
                dist = model.dist(x)
                u = dist.sample()
                value = model.critic(x).squeeze(-1)
                t_env = time.time()
                o, r, terminated, truncated, infos = env.step(u.clamp(env.action_low, env.action_high).numpy())
                env_time += time.time() - t_env
                buf_obs[t], buf_act[t], buf_val[t] = x, u, value
                buf_logp[t] = dist.log_prob(u).sum(-1)
                # time-outs bootstrap with the value of the step's state (rsl_rl's convention, as rl/ppo.h)
                buf_rew[t] = torch.as_tensor(np.array(r)) + gamma * value * torch.as_tensor(np.array(truncated))
                buf_done[t] = torch.as_tensor(np.array(terminated | truncated), dtype=torch.float32)
                window += [e["success"] for e in infos["episodes"]]
                obs = torch.as_tensor(np.array(o))
            last = model.critic(norm(obs)).squeeze(-1)
            adv, gae = torch.zeros(T, n), torch.zeros(n)
            for t in reversed(range(T)):
                nxt = last if t == T - 1 else buf_val[t + 1]
                delta = buf_rew[t] + gamma * nxt * (1 - buf_done[t]) - buf_val[t]
                gae = delta + gamma * lam * (1 - buf_done[t]) * gae
                adv[t] = gae
            ret = adv + buf_val
            adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        flat = [b.reshape(T * n, *b.shape[2:]) for b in (buf_obs, buf_act, buf_logp, ret, adv, buf_val)]
        for _ in range(epochs):
            perm = torch.randperm(T * n)
            for idx in perm.chunk(minibatches):
                x, u, old_logp, R, A, V = (b[idx] for b in flat)
                dist = model.dist(x)
                logp = dist.log_prob(u).sum(-1)
                ratio = (logp - old_logp).exp()
                surrogate = -torch.min(ratio * A, ratio.clamp(1 - clip, 1 + clip) * A).mean()
                v = model.critic(x).squeeze(-1)
                v_clipped = V + (v - V).clamp(-clip, clip)
                value_loss = torch.max((v - R) ** 2, (v_clipped - R) ** 2).mean()
                loss = surrogate + value_loss - 0.005 * dist.entropy().sum(-1).mean()
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(model.parameters(), 1.0)
                opt.step()
                with torch.no_grad():  # KL-adaptive learning rate (rsl_rl's schedule)
                    kl = (old_logp - logp).mean().item()
                    lr = opt.param_groups[0]["lr"]
                    lr = max(lr / 1.5, 1e-5) if kl > 2 * desired_kl else min(lr * 1.5, 1e-2) if kl < desired_kl / 2 else lr
                    opt.param_groups[0]["lr"] = lr
        if it % 10 == 0:
            rate = 100 * np.mean(window) if window else float("nan")
            print(f"iter {it:4d}  {time.time() - t0:6.1f} s  episodes {len(window):4d}  success {rate:5.1f}%  "
                  f"mean level {env.mean_level:.2f}  env steps/s {it * T * n / env_time:7.0f}", flush=True)
            window = []
    after = success_of_fresh_episodes(model, norm, args)
    print(f"after {it} iterations ({it * T * n} env steps, {time.time() - t0:.0f} s): success {100 * after:.1f}% of "
          f"{n} fresh episodes (before: {100 * before:.1f}%)")


if __name__ == "__main__":
    main()
