/* A task source and observer of a trustalloc team, written against Eclipse Cyclone DDS.
 *
 * It learns the team from trustalloc/team (the number of dimensions, the members, the declared
 * sources), submits tasks on trustalloc/task_requests, follows trustalloc/results until every
 * one of its tasks has a final state, and prints the coordinator's progress from
 * trustalloc/coordinator_status. Each task's instance is unregistered once its result is in, so
 * that neither this writer's history nor the coordinator's reader keeps it (what a source of an
 * open-ended team must do). Everything it relies on is in docs/interop.md: topic and type
 * names, the QoS a reader or writer must use, and what the coordinator rejects.
 *
 *   trustalloc-client -d DOMAIN [-s SOURCE] [-n TASKS] [-k DIMENSIONS] [-f FIRST_ID] [-t SECONDS]
 *                     [-r RATE] [-R RESULTS] [-q]
 *
 * -k overrides the team's number of dimensions (a wrong one is rejected by the coordinator).
 * -r submits RATE tasks per second while it follows the results (default: all at once).
 * -R rejoins the team with a new participant after every RESULTS results, once none of its
 *    tasks is in flight. Cyclone DDS 0.10 (Debian 12's) keeps about 0.35 KB for good for every
 *    instance a writer unregisters (fixed in Cyclone 11.0): a participant's domain is where that
 *    memory is, and deleting it frees it (and glibc's malloc_trim gives it back to the system).
 *    A client that runs for days needs it; 0 (the default) never rejoins.
 * -q prints no line per result.
 *
 * Exit status: 0 when every task submitted has a result, 1 on a timeout, 2 on bad arguments or a
 * DDS error. */
#include "dds/dds.h"
#include "trustalloc.h"

#include <inttypes.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_TASKS 10000000
#define BATCH 16

static void fail(const char *what, dds_return_t rc) {
  fprintf(stderr, "trustalloc-client: %s: %s\n", what, dds_strretcode(rc));
  exit(2);
}

static dds_entity_t check(dds_entity_t e, const char *what) {
  if (e < 0) fail(what, e);
  return e;
}

/* Reliable, XCDR1 (the only representation Fast DDS 2.9 reads and writes), and `durability`. */
static dds_qos_t *team_qos(dds_durability_kind_t durability) {
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, durability);
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

/* A reader of a topic the coordinator writes: EXCLUSIVE ownership (a SHARED reader matches
 * nothing), transient local (what was written before we joined arrives too). */
static dds_entity_t coordinator_reader(dds_entity_t participant, const dds_topic_descriptor_t *type,
                                       const char *name) {
  dds_entity_t topic = check(dds_create_topic(participant, type, name, NULL, NULL), name);
  dds_qos_t *qos = team_qos(DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_ownership(qos, DDS_OWNERSHIP_EXCLUSIVE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_entity_t reader = check(dds_create_reader(participant, topic, qos, NULL), name);
  dds_delete_qos(qos);
  return reader;
}

/* The team's description (SHARED, transient local: any reader gets the last one), waited for
 * until `deadline`; prints what it says. Returns its number of dimensions, 0 when none came. */
static long learn_team(dds_entity_t participant, const char *source, dds_time_t deadline) {
  dds_entity_t topic = check(
      dds_create_topic(participant, &trustalloc_msg_TeamDescription_desc, "trustalloc/team", NULL,
                       NULL),
      "trustalloc/team");
  dds_qos_t *qos = team_qos(DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_entity_t reader = check(dds_create_reader(participant, topic, qos, NULL), "team reader");
  dds_delete_qos(qos);
  long dimensions = 0;
  while (dimensions == 0 && dds_time() < deadline) {
    void *samples[1] = {NULL};
    dds_sample_info_t info[1];
    if (dds_take(reader, samples, info, 1, 1) == 1) {
      const trustalloc_msg_TeamDescription *t = samples[0];
      if (info[0].valid_data) {
        dimensions = (long)t->dimensions;
        int declared = 0;
        for (uint32_t i = 0; i < t->task_sources._length; ++i)
          declared |= strcmp(t->task_sources._buffer[i], source) == 0;
        printf("team of %s (protocol %u): %ld dimensions, %u agents, %s %s declared\n",
               t->coordinator_id, t->protocol_version, dimensions, t->agents._length, source,
               declared ? "is" : "is NOT");
        for (uint32_t i = 0; i < t->agents._length; ++i)
          printf("  %s (%s)\n", t->agents._buffer[i].agent_id, t->agents._buffer[i].kind);
      }
      dds_return_loan(reader, samples, 1);
    } else {
      dds_sleepfor(DDS_MSECS(20));
    }
  }
  dds_delete(reader);
  return dimensions;
}

/* Cyclone DDS's own default (`ParticipantIndex` none) binds each participant's unicast socket to
 * a port the kernel picks, and its peers go on sending to that port after it is gone (its lease
 * is 10 s; measured: a trustalloc team sent 120–311 datagrams to each port a rejoining client
 * had given up, until the team stopped 2.4–5.8 s later). Fast DDS 2.9 keeps domains apart by their ports alone (its
 * discovery does not carry the domain id), so a participant of another domain that binds that
 * port in the meantime (above domain 101 a domain's ports are in the kernel's ephemeral range)
 * hears this team's discovery and joins it: two teams on one host once exchanged samples so.
 * With an index the ports are the domain's own (7400 + 250 × domain + 10 + 2 × index; "auto": the
 * first index whose ports are free). Put first, so that the user's CYCLONEDDS_URI, after it,
 * has the last word. */
static void use_the_domains_own_ports(void) {
  static const char own_ports[] =
      "<CycloneDDS><Domain id=\"any\"><Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>119</MaxAutoParticipantIndex></Discovery></Domain></CycloneDDS>";
  const char *user = getenv("CYCLONEDDS_URI");
  if (!user || !*user) {
    setenv("CYCLONEDDS_URI", own_ports, 1);
    return;
  }
  const size_t n = sizeof own_ports + 1 + strlen(user);
  char *uri = malloc(n);
  if (!uri) return;
  snprintf(uri, n, "%s,%s", own_ports, user);
  setenv("CYCLONEDDS_URI", uri, 1);
  free(uri);
}

/* Everything this client has on the team's domain: deleted and made again to rejoin. */
struct session {
  dds_entity_t participant, results, status, requests;
};

/* A participant on `domain`, with its readers of results and status and its writer of task
 * requests. Creating the participant is tried up to five times: its sockets can find a port of
 * the domain taken for the moment (a port the kernel lent another socket: above domain 101 the
 * domain's ports are in Linux's ephemeral range, and a client that rejoins all day asks for new
 * sockets every time). */
static void join(struct session *s, dds_domainid_t domain) {
  for (int attempt = 1;; ++attempt) {
    s->participant = dds_create_participant(domain, NULL, NULL);
    if (s->participant >= 0) break;
    if (attempt == 5) fail("participant", s->participant);
    fprintf(stderr, "trustalloc-client: no participant (%s), attempt %d of 5; again in 0.5 s\n",
            dds_strretcode(s->participant), attempt);
    dds_sleepfor(DDS_MSECS(500));
  }
  s->results =
      coordinator_reader(s->participant, &trustalloc_msg_ResultBatch_desc, "trustalloc/results");
  s->status = coordinator_reader(s->participant, &trustalloc_msg_CoordinatorStatus_desc,
                                 "trustalloc/coordinator_status");
  dds_entity_t request_topic = check(
      dds_create_topic(s->participant, &trustalloc_msg_TaskRequest_desc,
                       "trustalloc/task_requests", NULL, NULL),
      "trustalloc/task_requests");
  /* The coordinator's reader asks for transient local: a writer must offer it. */
  dds_qos_t *qos = team_qos(DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  s->requests = check(dds_create_writer(s->participant, request_topic, qos, NULL), "writer");
  dds_delete_qos(qos);
}

/* Until the coordinator's reader has matched our writer (then nothing depends on how much
 * history this writer keeps for late joiners); 0, the session deleted, if not by `deadline`. */
static int matched(struct session *s, dds_domainid_t domain, dds_time_t deadline) {
  dds_publication_matched_status_t m = {0};
  while (m.current_count == 0 && dds_time() < deadline) {
    dds_get_publication_matched_status(s->requests, &m);
    if (m.current_count == 0) dds_sleepfor(DDS_MSECS(20));
  }
  if (m.current_count > 0) return 1;
  fprintf(stderr, "trustalloc-client: no coordinator on domain %u\n", (unsigned)domain);
  dds_delete(s->participant);
  return 0;
}

/* Requirements in [0, 1]^k, the same for the same task id. */
static void requirements_of(uint64_t id, uint32_t k, double *out) {
  uint64_t x = id * 6364136223846793005ULL + 1442695040888963407ULL;
  for (uint32_t i = 0; i < k; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    out[i] = (double)(x >> 11) / 9007199254740992.0; /* 2^53 */
  }
}

int main(int argc, char **argv) {
  dds_domainid_t domain = 0;
  const char *source = "cyclone-client";
  long tasks = 5, dimensions = 0, seconds = 60;
  uint64_t first = 1000000;
  double rate = 0.0;
  long rejoin = 0;
  int quiet = 0;
  int opt;
#ifdef __GLIBC__
  /* One malloc arena for every thread. Each participant starts its own threads; glibc gives a
   * thread that finds no free arena a new one, and never unmaps an arena once made, so a
   * client that rejoins gathers arenas (in a soak, five at minute 1, six at minute 13). The client's
   * few threads do little, so they share one heap, and malloc_trim hands it back whole. */
  mallopt(M_ARENA_MAX, 1);
#endif
  use_the_domains_own_ports();
  while ((opt = getopt(argc, argv, "d:s:n:k:f:t:r:R:q")) != -1) {
    switch (opt) {
      case 'd': domain = (dds_domainid_t)strtoul(optarg, NULL, 10); break;
      case 's': source = optarg; break;
      case 'n': tasks = strtol(optarg, NULL, 10); break;
      case 'k': dimensions = strtol(optarg, NULL, 10); break;
      case 'f': first = strtoull(optarg, NULL, 10); break;
      case 't': seconds = strtol(optarg, NULL, 10); break;
      case 'r': rate = strtod(optarg, NULL); break;
      case 'R': rejoin = strtol(optarg, NULL, 10); break;
      case 'q': quiet = 1; break;
      default:
        fprintf(stderr,
                "usage: %s -d DOMAIN -s SOURCE -n TASKS -k DIMENSIONS [-f FIRST_ID] [-t SECONDS] "
                "[-r RATE] [-R RESULTS] [-q]\n",
                argv[0]);
        return 2;
    }
  }
  if (tasks < 1 || tasks > MAX_TASKS || dimensions < 0 || dimensions > 64 || strlen(source) > 64 ||
      rate < 0 || rejoin < 0) {
    fprintf(stderr, "trustalloc-client: need 1..%d tasks, at most 64 dimensions, a source id of at "
                    "most 64 characters\n", MAX_TASKS);
    return 2;
  }

  const dds_time_t deadline = dds_time() + DDS_SECS(seconds);
  struct session team;
  join(&team, domain);
  const long described = learn_team(team.participant, source, deadline);
  if (dimensions == 0) dimensions = described;
  if (dimensions == 0) {
    fprintf(stderr, "trustalloc-client: no team described on domain %u\n", (unsigned)domain);
    dds_delete(team.participant);
    return 1;
  }
  if (!matched(&team, domain, deadline)) return 1;

  /* Tasks go out at `rate` (all at once without one) while the results come in. */
  static unsigned char done[MAX_TASKS / 8 + 1]; /* a bit per task: its result is in */
  double requirement[64];
  long submitted = 0, finished = 0;
  long finished_at_join = 0;
  int announced = 0;
  uint64_t completed = UINT64_MAX;
  const dds_time_t begin = dds_time();
  while (finished < tasks && dds_time() < deadline) {
    /* Every `rejoin` results, once none is in flight: a new participant (see the top). */
    const int rejoining = rejoin > 0 && finished - finished_at_join >= rejoin;
    if (rejoining && finished == submitted) {
      dds_delete(team.participant);
#ifdef __GLIBC__
      /* What the old participant held is free now: handed back to the system, not kept by
       * glibc (about 0.5 MB less between rejoins). */
      malloc_trim(0);
#endif
      join(&team, domain);
      if (!matched(&team, domain, deadline)) return 1;
      finished_at_join = finished;
      continue;
    }
    for (; submitted < tasks && !rejoining; ++submitted) {
      if (rate > 0 && dds_time() < begin + (dds_time_t)(1e9 * (double)submitted / rate)) break;
      trustalloc_msg_TaskRequest r;
      memset(&r, 0, sizeof r);
      r.task_id = first + (uint64_t)submitted;
      strcpy(r.source_id, source);
      requirements_of(r.task_id, (uint32_t)dimensions, requirement);
      r.requirements._length = r.requirements._maximum = (uint32_t)dimensions;
      r.requirements._buffer = requirement;
      r.arrival = 0.0;
      dds_return_t rc = dds_write(team.requests, &r);
      /* A reliable writer blocks while too much it wrote is unacknowledged, for at most its
       * max_blocking_time: a team that is behind. Not an error: take the results, then write
       * this task again. */
      if (rc == DDS_RETCODE_TIMEOUT) break;
      if (rc != DDS_RETCODE_OK) fail("write", rc);
    }
    if (submitted == tasks && !announced) {
      announced = 1;
      printf("submitted %ld tasks from %" PRIu64 " as %s\n", tasks, first, source);
      fflush(stdout);
    }
    void *samples[BATCH] = {NULL};
    dds_sample_info_t infos[BATCH];
    int n = dds_take(team.results, samples, infos, BATCH, BATCH);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const trustalloc_msg_ResultBatch *batch = samples[i];
      for (uint32_t k = 0; k < batch->entries._length; ++k) {
        const trustalloc_msg_ResultEntry *r = &batch->entries._buffer[k];
        if (r->task_id < first || r->task_id >= first + (uint64_t)submitted) continue; /* another source's */
        const uint64_t t = r->task_id - first;
        if (done[t / 8] & (1u << (t % 8))) continue;
        done[t / 8] |= (unsigned char)(1u << (t % 8));
        ++finished;
        /* Done with it: unregistered (and disposed), it leaves our history and the team's reader. */
        trustalloc_msg_TaskRequest key;
        memset(&key, 0, sizeof key);
        key.task_id = r->task_id;
        dds_return_t rc = dds_unregister_instance(team.requests, &key);
        if (rc != DDS_RETCODE_OK) fail("unregister", rc);
        if (quiet) continue;
        printf("result %" PRIu64 " assignee=%s %s%s\n", r->task_id, r->assignee,
               r->missed ? "missed" : (r->success ? "succeeded" : "failed"),
               r->agreed ? " agreed" : "");
      }
    }
    if (n > 0) dds_return_loan(team.results, samples, n);
    void *st[1] = {NULL};
    dds_sample_info_t st_info[1];
    if (dds_take(team.status, st, st_info, 1, 1) == 1) {
      const trustalloc_msg_CoordinatorStatus *s = st[0];
      if (st_info[0].valid_data && s->tasks_completed != completed && !quiet) {
        completed = s->tasks_completed;
        printf("coordinator %s: %" PRIu64 " published, %" PRIu64 " completed, %" PRIu64
               " pending\n", s->coordinator_id, s->tasks_published, s->tasks_completed,
               s->tasks_pending);
      }
      dds_return_loan(team.status, st, 1);
    }
    if (n == 0) dds_sleepfor(DDS_MSECS(rate > 0 ? 2 : 10));
  }
  printf("done: %ld of %ld results\n", finished, tasks);
  dds_delete(team.participant);
  return finished == tasks ? 0 : 1;
}
