/* A ROS 2-style client of a trustalloc team, written against Eclipse Cyclone DDS: everything it
 * uses is what a ROS 2 node sees through `ros-bridge` — the DDS topics behind the ROS 2 topics
 * /trustalloc/... (`rt/trustalloc/...`), the types rosidl would make of the messages in idl/ros2/msg/
 * (`trustalloc_msgs::msg::dds_::..._`), and ROS 2's QoS: reliable, keep last, SHARED ownership,
 * automatic liveliness; volatile, except the status it learns the team from (transient local,
 * as a "latched" ROS 2 subscription). No keys, no ownership, no team topic.
 *
 * It learns the team's dimensions from /trustalloc/status, submits tasks as client CLIENT on
 * /trustalloc/task_requests (and, with -b, that many invalid ones, which the bridge refuses on
 * /trustalloc/rejections), and follows /trustalloc/assignments and /trustalloc/results until
 * each valid task has its result and each invalid one its rejection.
 *
 *   trustalloc-ros2-client -d DOMAIN [-c CLIENT] [-n TASKS] [-b BAD] [-f FIRST_ID] [-t SECONDS]
 *
 * Exit status: 0 when every task has its result (and every invalid one its rejection), 1 on a
 * timeout, 2 on bad arguments or a DDS error. */
#include "dds/dds.h"
#include "trustalloc_msgs.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_TASKS 10000
#define BATCH 32
/* ROS 2's default depth is 10; a burst of results (a team decides several tasks at once) wants
 * more, and depth is no matching criterion. */
#define DEPTH 1000

typedef trustalloc_msgs_msg_dds__TaskRequest_ TaskRequest;
typedef trustalloc_msgs_msg_dds__Assignment_ Assignment;
typedef trustalloc_msgs_msg_dds__Result_ Result;
typedef trustalloc_msgs_msg_dds__Rejection_ Rejection;
typedef trustalloc_msgs_msg_dds__Status_ Status;

static void fail(const char *what, dds_return_t rc) {
  fprintf(stderr, "trustalloc-ros2-client: %s: %s\n", what, dds_strretcode(rc));
  exit(2);
}

static dds_entity_t check(dds_entity_t e, const char *what) {
  if (e < 0) fail(what, e);
  return e;
}

/* ROS 2's default QoS (rmw_qos_profile_default): reliable, volatile, keep last; `latched`:
 * transient local. XCDR1, as ROS 2 writes. */
static dds_qos_t *ros2_qos(int latched, int32_t depth) {
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

static dds_entity_t ros2_reader(dds_entity_t participant, const dds_topic_descriptor_t *type,
                                const char *name, int latched, int32_t depth) {
  dds_entity_t topic = check(dds_create_topic(participant, type, name, NULL, NULL), name);
  dds_qos_t *qos = ros2_qos(latched, depth);
  dds_entity_t reader = check(dds_create_reader(participant, topic, qos, NULL), name);
  dds_delete_qos(qos);
  return reader;
}

/* Requirements in [0, 1]^k, the same for the same task id. */
static void requirements_of(uint64_t id, uint32_t k, double *out) {
  uint64_t x = id * 6364136223846793005ULL + 1442695040888963407ULL;
  for (uint32_t i = 0; i < k; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    out[i] = (double)(x >> 11) / 9007199254740992.0; /* 2^53 */
  }
}

/* The team's description from the bridge's status (transient local: the latest one arrives at
 * once); prints it. Its number of dimensions, 0 when no status came by `deadline`. */
static uint32_t learn_team(dds_entity_t status, dds_time_t deadline) {
  uint32_t dimensions = 0;
  while (dimensions == 0 && dds_time() < deadline) {
    void *samples[1] = {NULL};
    dds_sample_info_t info[1];
    if (dds_take(status, samples, info, 1, 1) == 1) {
      const Status *s = samples[0];
      if (info[0].valid_data && s->dimensions > 0) {
        dimensions = s->dimensions;
        printf("team: %u dimensions, %u agents:", dimensions, s->agents._length);
        for (uint32_t i = 0; i < s->agents._length; ++i) printf(" %s", s->agents._buffer[i]);
        printf("\n");
      }
      dds_return_loan(status, samples, 1);
    } else {
      dds_sleepfor(DDS_MSECS(20));
    }
  }
  return dimensions;
}

int main(int argc, char **argv) {
  dds_domainid_t domain = 0;
  const char *client = "ros2-client";
  long tasks = 5, bad = 0, seconds = 60;
  uint64_t first = 2000000;
  int opt;
  while ((opt = getopt(argc, argv, "d:c:n:b:f:t:")) != -1) {
    switch (opt) {
      case 'd': domain = (dds_domainid_t)strtoul(optarg, NULL, 10); break;
      case 'c': client = optarg; break;
      case 'n': tasks = strtol(optarg, NULL, 10); break;
      case 'b': bad = strtol(optarg, NULL, 10); break;
      case 'f': first = strtoull(optarg, NULL, 10); break;
      case 't': seconds = strtol(optarg, NULL, 10); break;
      default:
        fprintf(stderr, "usage: %s -d DOMAIN [-c CLIENT] [-n TASKS] [-b BAD] [-f FIRST_ID] "
                        "[-t SECONDS]\n", argv[0]);
        return 2;
    }
  }
  if (tasks < 1 || bad < 0 || tasks + bad > MAX_TASKS || strlen(client) > 64) {
    fprintf(stderr, "trustalloc-ros2-client: need 1..%d tasks in all, a client id of at most 64 "
                    "characters\n", MAX_TASKS);
    return 2;
  }

  dds_entity_t participant = check(dds_create_participant(domain, NULL, NULL), "participant");
  const dds_time_t deadline = dds_time() + DDS_SECS(seconds);
  dds_entity_t status = ros2_reader(participant, &trustalloc_msgs_msg_dds__Status__desc,
                                    "rt/trustalloc/status", 1, 1);
  const uint32_t dimensions = learn_team(status, deadline);
  if (dimensions == 0) {
    fprintf(stderr, "trustalloc-ros2-client: no ros-bridge status on domain %u\n",
            (unsigned)domain);
    dds_delete(participant);
    return 1;
  }
  dds_entity_t assignments = ros2_reader(participant, &trustalloc_msgs_msg_dds__Assignment__desc,
                                         "rt/trustalloc/assignments", 0, DEPTH);
  dds_entity_t results = ros2_reader(participant, &trustalloc_msgs_msg_dds__Result__desc,
                                     "rt/trustalloc/results", 0, DEPTH);
  dds_entity_t rejections = ros2_reader(participant, &trustalloc_msgs_msg_dds__Rejection__desc,
                                        "rt/trustalloc/rejections", 0, DEPTH);
  dds_entity_t topic = check(dds_create_topic(participant, &trustalloc_msgs_msg_dds__TaskRequest__desc,
                                              "rt/trustalloc/task_requests", NULL, NULL),
                             "rt/trustalloc/task_requests");
  dds_qos_t *qos = ros2_qos(0, DEPTH);
  dds_entity_t requests = check(dds_create_writer(participant, topic, qos, NULL), "writer");
  dds_delete_qos(qos);

  /* Volatile: submit once the bridge's reader, and our readers its writers, have matched. */
  int ready = 0;
  while (!ready && dds_time() < deadline) {
    dds_publication_matched_status_t matched = {0};
    dds_get_publication_matched_status(requests, &matched);
    ready = matched.current_count > 0;
    const dds_entity_t readers[3] = {assignments, results, rejections};
    for (int i = 0; i < 3; ++i) {
      dds_subscription_matched_status_t heard = {0};
      dds_get_subscription_matched_status(readers[i], &heard);
      ready = ready && heard.current_count > 0;
    }
    if (!ready) dds_sleepfor(DDS_MSECS(20));
  }
  if (!ready) {
    fprintf(stderr, "trustalloc-ros2-client: no ros-bridge on domain %u\n", (unsigned)domain);
    dds_delete(participant);
    return 1;
  }

  double requirement[65];
  for (long t = 0; t < tasks + bad; ++t) {
    TaskRequest r;
    memset(&r, 0, sizeof r);
    strcpy(r.client_id, client);
    r.task_id = first + (uint64_t)t;
    requirements_of(r.task_id, dimensions, requirement);
    r.requirements._length = r.requirements._maximum = dimensions;
    if (t >= tasks) { /* invalid on purpose: one dimension too many, or a value above 1 */
      if ((t - tasks) % 2 == 0) r.requirements._length = r.requirements._maximum = dimensions + 1;
      else requirement[0] = 1.5;
    }
    r.requirements._buffer = requirement;
    dds_return_t rc = dds_write(requests, &r);
    if (rc != DDS_RETCODE_OK) fail("write", rc);
  }
  printf("submitted %ld tasks from %" PRIu64 " as %s, and %ld invalid ones\n", tasks, first,
         client, bad);
  fflush(stdout);

  static unsigned char done[MAX_TASKS], decided[MAX_TASKS];
  long finished = 0, refused = 0, assigned = 0;
  while ((finished < tasks || refused < bad) && dds_time() < deadline) {
    int got = 0;
    void *samples[BATCH] = {NULL};
    dds_sample_info_t infos[BATCH];
    int n = dds_take(results, samples, infos, BATCH, BATCH);
    for (int i = 0; i < n; ++i) {
      const Result *r = samples[i];
      if (!infos[i].valid_data || strcmp(r->client_id, client) != 0) continue; /* not ours */
      if (r->task_id < first || r->task_id >= first + (uint64_t)tasks || done[r->task_id - first])
        continue;
      done[r->task_id - first] = 1;
      ++finished;
      printf("result %" PRIu64 " client=%s assignee=%s %s\n", r->task_id, r->client_id,
             r->assignee, r->missed ? "missed" : (r->success ? "succeeded" : "failed"));
    }
    if (n > 0) dds_return_loan(results, samples, n);
    got += n;
    n = dds_take(assignments, samples, infos, BATCH, BATCH);
    for (int i = 0; i < n; ++i) {
      const Assignment *a = samples[i];
      if (!infos[i].valid_data || strcmp(a->client_id, client) != 0) continue;
      if (a->task_id < first || a->task_id >= first + (uint64_t)tasks ||
          decided[a->task_id - first])
        continue;
      decided[a->task_id - first] = 1;
      ++assigned;
      printf("assignment %" PRIu64 " client=%s assignee=%s\n", a->task_id, a->client_id,
             a->assignee);
    }
    if (n > 0) dds_return_loan(assignments, samples, n);
    got += n;
    n = dds_take(rejections, samples, infos, BATCH, BATCH);
    for (int i = 0; i < n; ++i) {
      const Rejection *r = samples[i];
      if (!infos[i].valid_data || strcmp(r->client_id, client) != 0) continue;
      ++refused;
      printf("rejected %" PRIu64 " client=%s: %s\n", r->task_id, r->client_id, r->reason);
    }
    if (n > 0) dds_return_loan(rejections, samples, n);
    got += n;
    if (got == 0) dds_sleepfor(DDS_MSECS(10));
  }
  /* The bridge's latest status (it keeps the last one for late readers). */
  void *st[1] = {NULL};
  dds_sample_info_t st_info[1];
  if (dds_read(status, st, st_info, 1, 1) == 1) {
    const Status *s = st[0];
    if (st_info[0].valid_data)
      printf("status of %s: %" PRIu64 " published, %" PRIu64 " completed, %" PRIu64
             " bridged, %" PRIu64 " refused\n", s->coordinator_id[0] ? s->coordinator_id : "-",
             s->tasks_published, s->tasks_completed, s->requests_bridged, s->requests_rejected);
    dds_return_loan(status, st, 1);
  }
  printf("done: %ld of %ld results, %ld assignments, %ld of %ld rejections\n", finished, tasks,
         assigned, refused, bad);
  dds_delete(participant);
  return finished == tasks && refused == bad ? 0 : 1;
}
